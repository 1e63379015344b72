# host_sim/ground.extra.mk - ground analysis tools (issue 6): osf-trace, osf-sim, osf-mc,
# osf-curves, their tests and the `ground-run` part of `make run`.
GROUND_SRC      := host_sim/ground.c host_sim/atmos.c
GROUND_HDR      := host_sim/ground.h host_sim/atmos.h
GROUND_OBJ       = $(patsubst host_sim/%.c,$(BUILD)/obj/host/%.o,$(GROUND_SRC))
GROUND_SAN_OBJ   = $(patsubst host_sim/%.c,$(BUILD)/san/host/%.o,$(GROUND_SRC))
GROUND_TOOLS     = osf-trace osf-sim osf-curves osf-mc
GROUND_BINS      = $(addprefix $(BUILD)/bin/,$(GROUND_TOOLS))
GROUND_SAN_BINS  = $(addprefix $(BUILD)/san/bin/,$(GROUND_TOOLS))

HOST_TOOLS  += $(GROUND_BINS)
EXTRA_TESTS += ground-test
RUN_TARGETS += ground-run

# the lead's pattern rules build bin/osf-<x> from <x>.c; these add the ground objects
$(GROUND_BINS): $(GROUND_OBJ)
$(GROUND_SAN_BINS): $(GROUND_SAN_OBJ)
$(patsubst host_sim/%.c,$(BUILD)/obj/host/%.o,$(GROUND_SRC) host_sim/trace.c host_sim/sim.c host_sim/curves.c host_sim/mc.c): $(GROUND_HDR)
$(patsubst host_sim/%.c,$(BUILD)/san/host/%.o,$(GROUND_SRC) host_sim/trace.c host_sim/sim.c host_sim/curves.c host_sim/mc.c): $(GROUND_HDR)

GROUND_TESTS    := tests/test_ground_atmos.c tests/test_ground_trace.c tests/test_ground_closed.c \
                   tests/test_ground_mc.c
GROUND_TEST_BIN  = $(patsubst tests/%.c,$(TEST_BIN)/%,$(GROUND_TESTS))

$(TEST_BIN)/test_ground_%: tests/test_ground_%.c tests/osf_test.h $(GROUND_HDR) $(GROUND_SAN_OBJ) $(FSW_SAN_OBJ) $(HOSTLIB_SAN_OBJ)
	@mkdir -p $(@D)
	$(HOST_CC) $(TEST_CFLAGS) $(call KIND_DEF,$(NUMERIC)) $< $(GROUND_SAN_OBJ) $(FSW_SAN_OBJ) $(HOSTLIB_SAN_OBJ) -o $@ -lm

ground-test: $(GROUND_TEST_BIN) $(GROUND_SAN_BINS)
	@sh tests/ground.sh $(TEST_BIN) $(BUILD)/san/bin $(BUILD)/ground-test

# ---- make run: figures and reports into $(OUT)/ground ----
ground-run: $(GROUND_BINS)
	@sh host_sim/ground_run.sh $(BUILD)/bin $(OUT)

.PHONY: ground-test ground-run
