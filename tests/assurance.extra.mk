# tests/assurance.extra.mk - assurance (issue 5): fuzzing, static analysis, coverage, EVA.
#
#   make test                      runs `assurance-test`: for every kind of ASSURE_KINDS a short
#                                  fuzz pass, the static analysers and the coverage gate, then
#                                  `make prove`; one summary line per check (tests/assurance.sh)
#   make fuzz FUZZ_SECONDS=N       every fuzz target of every kind for N seconds each
#   make prove                     Frama-C EVA on fsw/ for PROVE_KINDS (zero alarms)
#   make static                    cppcheck + MISRA addon, clang-tidy, gcc -fanalyzer per kind
#   make cover                     gcovr over the host suites, 100 % line and branch of fsw/
# Outputs under build/host-<kind>/assure/ and build/assure/ (logs, figures.txt).

# Kinds: every kind is fuzzed; the static and coverage gates of make test hold for
# GATE_KINDS, EVA for PROVE_KINDS (every kind). Override any list on the command line.
ASSURE_KINDS  ?= double float fixed
GATE_KINDS    ?= double float fixed
PROVE_KINDS   ?= double float fixed
FUZZ_SECONDS  ?= 60
FUZZ_TEST_SECONDS ?= 6
FUZZ_TARGETS  := table predict csv

EXTRA_TESTS += assurance-test

ASSURE     = $(BUILD)/assure
ASSURE_TOP = build/assure
CLANG     ?= clang
FUZZ_CFLAGS = -std=c99 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
              -fno-omit-frame-pointer -D_POSIX_C_SOURCE=200809L -Iinclude -Ifsw -Ihost_sim \
              -Itests/fuzz -Itests $(call KIND_DEF,$(NUMERIC))
FUZZ_HDR   = tests/fuzz/fuzz_check.h tests/osf_test_image.h host_sim/osf_kind.h $(FSW_HDR)

.PHONY: assurance-test assure-kind fuzz fuzz-kind prove static static-kind cover cover-kind \
        fuzz-bins

# ---------------------------------------------------------------- fuzzing (libFuzzer)
$(ASSURE)/fuzz/fuzz_table: tests/fuzz/fuzz_table.c $(FUZZ_HDR) $(FSW_SRC)
	@mkdir -p $(@D)
	$(CLANG) $(FUZZ_CFLAGS) tests/fuzz/fuzz_table.c $(FSW_SRC) -o $@ -lm

$(ASSURE)/fuzz/fuzz_predict: tests/fuzz/fuzz_predict.c $(FUZZ_HDR) $(FSW_SRC) $(GEN)/mains_table.c $(GEN)/drogues_table.c
	@mkdir -p $(@D)
	$(CLANG) $(FUZZ_CFLAGS) tests/fuzz/fuzz_predict.c $(GEN)/mains_table.c $(GEN)/drogues_table.c \
	    $(FSW_SRC) -o $@ -lm

$(ASSURE)/fuzz/fuzz_csv: tests/fuzz/fuzz_csv.c $(FUZZ_HDR) $(FSW_SRC) host_sim/tablegen.c $(HOSTLIB_SRC) $(HOST_HDR)
	@mkdir -p $(@D)
	$(CLANG) $(FUZZ_CFLAGS) -Wno-unused-function tests/fuzz/fuzz_csv.c $(HOSTLIB_SRC) $(FSW_SRC) \
	    -o $@ -lm

fuzz-bins: $(addprefix $(ASSURE)/fuzz/fuzz_,$(FUZZ_TARGETS))

# FUZZ_RUN_SECONDS per target. The CSV target runs in every kind: the reader is host code,
# but each kind's osf-tablegen self-checks its table through that kind's flight loader.
FUZZ_RUN_SECONDS ?= $(FUZZ_SECONDS)
fuzz-kind: fuzz-bins
	@for t in $(FUZZ_TARGETS); do \
	    sh tests/fuzz/run.sh $(NUMERIC) $$t $(ASSURE)/fuzz/fuzz_$$t $(FUZZ_RUN_SECONDS) \
	        $(ASSURE)/fuzz tests/fuzz/corpus/$$t || exit 1; \
	done

fuzz:
	@for k in $(ASSURE_KINDS); do \
	    $(MAKE) --no-print-directory NUMERIC=$$k FUZZ_RUN_SECONDS=$(FUZZ_SECONDS) fuzz-kind || exit 1; \
	done

# ---------------------------------------------------------------- static analysis
MISRA_ADDON   = $(ASSURE_TOP)/misra.json
STATIC_DEFS   = $(call KIND_DEF,$(NUMERIC)) -Iinclude -Ifsw
FSW_STATIC    = $(FSW_SRC)

$(MISRA_ADDON): tests/static/misra_rules.txt tests/assurance.extra.mk
	@mkdir -p $(@D)
	@printf '{"script": "misra.py", "args": ["--rule-texts=%s"]}\n' \
	    "$(CURDIR)/tests/static/misra_rules.txt" > $@

static-kind: $(MISRA_ADDON)
	@sh tests/static/run.sh $(NUMERIC) "$(CURDIR)/$(MISRA_ADDON)" "$(ASSURE)/static" \
	    "$(STATIC_DEFS)" "$(FSW_CFLAGS) $(call KIND_DEF,$(NUMERIC))" $(FSW_STATIC)

static:
	@for k in $(ASSURE_KINDS); do \
	    STATIC_RAW=1 $(MAKE) --no-print-directory NUMERIC=$$k static-kind || exit 1; done

# ---------------------------------------------------------------- coverage (gcc + gcovr)
COV        = $(ASSURE)/cov
COV_FSW    = $(patsubst fsw/%.c,$(COV)/fsw/%.o,$(FSW_SRC))
COV_HOSTLIB = $(patsubst host_sim/%.c,$(COV)/host/%.o,$(HOSTLIB_SRC))
COVER_TESTS := $(wildcard tests/test_cover_*.c)
COV_CFLAGS  = -O0 -g --coverage -fprofile-update=atomic
# every host suite of the flight module, plus the coverage suites
COV_SUITES  = $(FSW_TESTS) $(HOST_TESTS) $(COVER_TESTS) $(KINDS_COV_TESTS)
# the numeric-kind suites (tests/kinds.extra.mk) exercise the decoders of every kind
KINDS_COV_TESTS = $(wildcard tests/test_kinds_decode.c tests/test_kinds_sweep.c) \
    $(if $(filter fixed,$(NUMERIC)),$(wildcard tests/test_kinds_range.c tests/test_kinds_golden.c))
COV_BINS    = $(patsubst tests/%.c,$(COV)/bin/%,$(COV_SUITES))

$(COV)/fsw/%.o: fsw/%.c $(FSW_HDR)
	@mkdir -p $(@D)
	$(HOST_CC) $(FSW_CFLAGS) $(call KIND_DEF,$(NUMERIC)) $(COV_CFLAGS) -c $< -o $@

$(COV)/host/%.o: host_sim/%.c $(HOST_HDR) $(FSW_HDR)
	@mkdir -p $(@D)
	$(HOST_CC) $(HOST_CFLAGS) $(call KIND_DEF,$(NUMERIC)) -O1 -c $< -o $@

$(COV)/bin/test_fsw: tests/test_fsw.c tests/osf_test.h $(GEN)/mains_table.c $(GEN)/drogues_table.c $(COV_FSW)
	@mkdir -p $(@D)
	$(HOST_CC) $(TEST_CFLAGS) $(call KIND_DEF,$(NUMERIC)) --coverage tests/test_fsw.c \
	    $(GEN)/mains_table.c $(GEN)/drogues_table.c $(COV_FSW) -o $@ -lm

$(COV)/bin/test_cover_%: tests/test_cover_%.c tests/osf_test.h tests/osf_test_image.h $(GEN)/mains_table.c $(GEN)/drogues_table.c $(COV_FSW) $(COV_HOSTLIB)
	@mkdir -p $(@D)
	$(HOST_CC) $(TEST_CFLAGS) $(call KIND_DEF,$(NUMERIC)) -Ifsw --coverage $< \
	    $(GEN)/mains_table.c $(GEN)/drogues_table.c $(COV_FSW) $(COV_HOSTLIB) -o $@ -lm

$(COV)/bin/test_%: tests/test_%.c tests/osf_test.h $(COV_FSW) $(COV_HOSTLIB)
	@mkdir -p $(@D)
	$(HOST_CC) $(TEST_CFLAGS) $(call KIND_DEF,$(NUMERIC)) -Ifsw -Wno-format-truncation --coverage $< $(COV_FSW) \
	    $(COV_HOSTLIB) -o $@ -lm

cover-kind: $(COV_BINS) $(GEN)/mains.osft $(GEN)/drogues.osft
	@sh tests/assurance_cover.sh $(NUMERIC) $(COV) $(GEN) $(COV_BINS)

cover:
	@for k in $(ASSURE_KINDS); do $(MAKE) --no-print-directory NUMERIC=$$k cover-kind || exit 1; done

# ---------------------------------------------------------------- Frama-C EVA
EVA_DIR = $(ASSURE)/eva
prove-kind: $(GEN)/mains_table.c $(GEN)/drogues_table.c
	@sh tests/eva/run.sh $(NUMERIC) $(EVA_DIR) "$(GEN)" $(FSW_SRC)

prove:
	@for k in $(PROVE_KINDS); do $(MAKE) --no-print-directory NUMERIC=$$k prove-kind || exit 1; done

# ---------------------------------------------------------------- in make test
assure-kind:
	@sh tests/assurance.sh kind $(NUMERIC) "$(MAKE) --no-print-directory NUMERIC=$(NUMERIC)" \
	    $(FUZZ_TEST_SECONDS) "fuzz $(if $(filter $(NUMERIC),$(GATE_KINDS)),static cover)"

assurance-test:
	@rm -f $(ASSURE_TOP)/figures.txt
	@for k in $(ASSURE_KINDS); do $(MAKE) --no-print-directory NUMERIC=$$k assure-kind || exit 1; done
	@sh tests/assurance.sh prove "$(PROVE_KINDS)" "$(MAKE) --no-print-directory" 0 prove
