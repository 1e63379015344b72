# tests/kinds.extra.mk - numeric kinds (issue 3): the float and fixed kinds' suites, run for
# double, float and fixed by `make test`; `make golden` regenerates the fixed golden vectors.
EXTRA_TESTS += test-kinds

KINDS_TEST_BIN = $(TEST_BIN)/test_kinds_decode $(TEST_BIN)/test_kinds_sweep \
                 $(if $(filter fixed,$(NUMERIC)),$(TEST_BIN)/test_kinds_range $(TEST_BIN)/test_kinds_golden)

# the kinds' tests reach the private fsw headers (osf_fixed.h, osf_internal.h)
$(TEST_BIN)/test_kinds_%: TEST_CFLAGS += -Ifsw
$(TEST_BIN)/test_kinds_range: fsw/osf_fixed.h fsw/osf_internal.h
$(TEST_BIN)/test_kinds_decode: fsw/osf_fixed.h fsw/osf_internal.h
$(TEST_BIN)/test_kinds_golden: tests/golden/fixed_vectors.h

test-kinds-kind: $(KINDS_TEST_BIN) $(GEN)/mains.osft $(GEN)/drogues.osft
	@sh tests/kinds.sh $(NUMERIC) $(TEST_BIN) $(GEN) $(BUILD)/kinds-nofp

test-kinds:
	@for k in double float fixed; do $(MAKE) --no-print-directory NUMERIC=$$k test-kinds-kind || exit 1; done

# ---- make golden: regenerate tests/golden/fixed_vectors.h (then review and commit) ----
GOLDEN_GEN = build/host-fixed/bin/gen_golden
build/host-fixed/bin/gen_golden: tests/gen_golden.c $(FSW_HDR) $(HOST_HDR)
	@$(MAKE) --no-print-directory NUMERIC=fixed build/host-fixed/obj/host/osf_host.o \
	    $(patsubst fsw/%.c,build/host-fixed/obj/fsw/%.o,$(FSW_SRC))
	@mkdir -p $(@D)
	$(HOST_CC) -std=c99 -Wall -Wextra -Werror -D_POSIX_C_SOURCE=200809L -Iinclude -Ihost_sim \
	    -DOSF_NUMERIC_FIXED -O2 tests/gen_golden.c build/host-fixed/obj/host/osf_host.o \
	    $(patsubst fsw/%.c,build/host-fixed/obj/fsw/%.o,$(FSW_SRC)) -o $@ -lm

golden: $(GOLDEN_GEN)
	@$(MAKE) --no-print-directory NUMERIC=fixed build/host-fixed/gen/mains.osft build/host-fixed/gen/drogues.osft
	@mkdir -p tests/golden
	$(GOLDEN_GEN) build/host-fixed/gen/mains.osft build/host-fixed/gen/drogues.osft > tests/golden/fixed_vectors.h.tmp
	@mv tests/golden/fixed_vectors.h.tmp tests/golden/fixed_vectors.h
	@echo "golden: tests/golden/fixed_vectors.h written; review the diff and commit it"

.PHONY: test-kinds test-kinds-kind golden
