# tests/ - make test runs every suite; test-host runs the host suites for every kind.
TEST_KINDS ?= double float fixed
SAN_BIN   = $(BUILD)/san/bin
TEST_BIN  = $(BUILD)/san/tests
GEN       = $(BUILD)/gen

# Flight-module suite: freestanding-friendly (printf only), also built for the targets.
FSW_TESTS := tests/test_fsw.c
# Host-only suites.
HOST_TESTS := tests/test_cos.c tests/test_tables.c

# Bundled tables as images and C sources, made by the (sanitized) generator.
$(GEN)/mains.osft $(GEN)/mains_table.c: $(SAN_BIN)/osf-tablegen host_sim/data/mains.conf host_sim/data/mains_pcdtv.csv
	@mkdir -p $(GEN)
	@sh tests/gen_tables.sh $(SAN_BIN) host_sim/data $(GEN) mains
$(GEN)/drogues.osft $(GEN)/drogues_table.c: $(SAN_BIN)/osf-tablegen host_sim/data/drogues.conf host_sim/data/drogues_pcdtv.csv
	@mkdir -p $(GEN)
	@sh tests/gen_tables.sh $(SAN_BIN) host_sim/data $(GEN) drogues

TEST_CFLAGS = -std=c99 -Wall -Wextra -Werror -Iinclude -Ihost_sim -Itests -O1 -g $(SAN) \
              -D_POSIX_C_SOURCE=200809L

$(TEST_BIN)/test_fsw: tests/test_fsw.c tests/osf_test.h tests/osf_test_image.h $(GEN)/mains_table.c $(GEN)/drogues_table.c $(FSW_SAN_OBJ)
	@mkdir -p $(@D)
	$(HOST_CC) $(TEST_CFLAGS) $(call KIND_DEF,$(NUMERIC)) tests/test_fsw.c $(GEN)/mains_table.c $(GEN)/drogues_table.c $(FSW_SAN_OBJ) -o $@ -lm

$(TEST_BIN)/test_%: tests/test_%.c tests/osf_test.h $(FSW_SAN_OBJ) $(HOSTLIB_SAN_OBJ)
	@mkdir -p $(@D)
	$(HOST_CC) $(TEST_CFLAGS) $(call KIND_DEF,$(NUMERIC)) $< $(FSW_SAN_OBJ) $(HOSTLIB_SAN_OBJ) -o $@ -lm

test-kind: $(TEST_BIN)/test_fsw $(patsubst tests/%.c,$(TEST_BIN)/%,$(HOST_TESTS)) $(SAN_BIN)/osf-tablegen $(SAN_BIN)/osf-predict $(GEN)/mains.osft $(GEN)/drogues.osft
	@sh tests/run.sh $(NUMERIC) $(TEST_BIN) $(SAN_BIN) $(GEN)

test-host:
	@for k in $(TEST_KINDS); do $(MAKE) --no-print-directory NUMERIC=$$k test-kind || exit 1; done
.PHONY: test-kind
