# osf - one entry point. See README.md.
#   make                      host tools -> build/host-$(NUMERIC)/bin/
#   make run                  generate the bundled tables, report, example predictions
#   make test                 every test suite (host, sanitizers, targets, analysers)
#   make NUMERIC=double|float|fixed
#   make TARGET=<name> NUMERIC=<kind>   (see port/port.mk)

NUMERIC ?= double
TARGET  ?= host
KINDS   := double float fixed

ifeq ($(filter $(NUMERIC),$(KINDS)),)
$(error NUMERIC must be one of: $(KINDS))
endif

KIND_UPPER = $(shell echo $(1) | tr a-z A-Z)
KIND_DEF   = -DOSF_NUMERIC_$(call KIND_UPPER,$(1))

CC      ?= cc
HOST_CC ?= gcc
STRICT  := -std=c99 -pedantic -Wall -Wextra -Wconversion -Wshadow -Wdouble-promotion \
           -Wundef -Werror
SAN     := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
OPT     ?= -O2
# Host tools are hosted C99 with POSIX (rename, fsync); still warning-clean.
HOST_CFLAGS = $(STRICT) -Wno-double-promotion -D_POSIX_C_SOURCE=200809L -Iinclude -Ihost_sim

BUILD    = build/host-$(NUMERIC)
OUT      = build/out

.PHONY: all run test bench fuzz prove clean test-host
.DEFAULT_GOAL := all

include fsw/fsw.mk
include host_sim/host_sim.mk
include tests/tests.mk
-include port/port.mk
-include $(wildcard */*.extra.mk)

all: $(HOST_TOOLS)

# Every suite appends "passed failed" to build/test-summary; the last line sums them.
test:
	@mkdir -p build && rm -f build/test-summary
	@$(MAKE) --no-print-directory test-host $(EXTRA_TESTS)
	@sh tests/summary.sh

clean:
	rm -rf build
