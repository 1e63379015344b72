# host_sim/ - ground and host tools (hosted C). Built per numeric kind into $(BUILD)/bin/.
HOSTLIB_SRC := host_sim/osf_host.c
HOST_HDR    := host_sim/osf_host.h host_sim/osf_kind.h $(wildcard host_sim/osf_kind_fixed.h)

# objects: $(BUILD)/obj (optimised) and $(BUILD)/san (sanitizers, for tests)
FSW_OBJ     = $(patsubst fsw/%.c,$(BUILD)/obj/fsw/%.o,$(FSW_SRC))
FSW_SAN_OBJ = $(patsubst fsw/%.c,$(BUILD)/san/fsw/%.o,$(FSW_SRC))
HOSTLIB_OBJ     = $(patsubst host_sim/%.c,$(BUILD)/obj/host/%.o,$(HOSTLIB_SRC))
HOSTLIB_SAN_OBJ = $(patsubst host_sim/%.c,$(BUILD)/san/host/%.o,$(HOSTLIB_SRC))

HOST_TOOLS += $(BUILD)/bin/osf-tablegen $(BUILD)/bin/osf-predict

$(BUILD)/obj/fsw/%.o: fsw/%.c $(FSW_HDR)
	@mkdir -p $(@D)
	$(HOST_CC) $(FSW_CFLAGS) $(call KIND_DEF,$(NUMERIC)) $(OPT) -c $< -o $@

$(BUILD)/san/fsw/%.o: fsw/%.c $(FSW_HDR)
	@mkdir -p $(@D)
	$(HOST_CC) $(FSW_CFLAGS) $(call KIND_DEF,$(NUMERIC)) -O1 -g $(SAN) -c $< -o $@

$(BUILD)/obj/host/%.o: host_sim/%.c $(HOST_HDR) $(FSW_HDR)
	@mkdir -p $(@D)
	$(HOST_CC) $(HOST_CFLAGS) $(call KIND_DEF,$(NUMERIC)) $(OPT) -c $< -o $@

$(BUILD)/san/host/%.o: host_sim/%.c $(HOST_HDR) $(FSW_HDR)
	@mkdir -p $(@D)
	$(HOST_CC) $(HOST_CFLAGS) $(call KIND_DEF,$(NUMERIC)) -O1 -g $(SAN) -c $< -o $@

$(BUILD)/bin/osf-%: $(BUILD)/obj/host/%.o $(HOSTLIB_OBJ) $(FSW_OBJ)
	@mkdir -p $(@D)
	$(HOST_CC) $^ -o $@ -lm

$(BUILD)/san/bin/osf-%: $(BUILD)/san/host/%.o $(HOSTLIB_SAN_OBJ) $(FSW_SAN_OBJ)
	@mkdir -p $(@D)
	$(HOST_CC) $(SAN) $^ -o $@ -lm

# binaries are named after their source: osf-tablegen <- tablegen.c
.SECONDARY:

# ---- make run: the main job ----
DATA      := host_sim/data
RUN_BIN    = $(BUILD)/bin
run: all
	@mkdir -p $(OUT)
	@sh host_sim/run.sh $(RUN_BIN) $(DATA) $(OUT)
	@for t in $(RUN_TARGETS); do $(MAKE) --no-print-directory $$t || exit 1; done
