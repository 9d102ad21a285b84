# tools/kestrel-mavlink: decode/encode/sign MAVLink from the command line (an edge tool). The key
# file loader is POSIX and reusable by the firmware, so it goes into the backend archive.
BACKEND_SRCS += tools/kestrel-mavlink/KeyFile.cpp

KESTREL_MAVLINK_TOOL_SRCS := tools/kestrel-mavlink/Json.cpp tools/kestrel-mavlink/MavJson.cpp \
  tools/kestrel-mavlink/Streams.cpp

PROGRAMS += kestrel-mavlink
kestrel-mavlink_SRCS := tools/kestrel-mavlink/main.cpp $(KESTREL_MAVLINK_TOOL_SRCS)

TEST_SUITES += kestrel_mavlink_tests
kestrel_mavlink_tests_SRCS := test/TestMain.cpp tools/kestrel-mavlink/test/JsonTest.cpp \
  tools/kestrel-mavlink/test/EncodeDecodeTest.cpp tools/kestrel-mavlink/test/KeyFileTest.cpp \
  $(KESTREL_MAVLINK_TOOL_SRCS)

# Drives the built binary end to end (encode | decode | encode, sign, errors).
.PHONY: kestrel-mavlink-roundtrip
kestrel-mavlink-roundtrip: $(BUILD)/kestrel-mavlink
	@bash tools/kestrel-mavlink/test/roundtrip.sh $(BUILD)/kestrel-mavlink

# libFuzzer over the JSON side (jsonToFrame, decode -> encode); run with `make fuzz-kestrel-mavlink`.
KESTREL_MAVLINK_FUZZ_BIN := build/fuzz/kestrel_mavlink_json_fuzz
$(KESTREL_MAVLINK_FUZZ_BIN): tools/kestrel-mavlink/fuzz/FuzzJson.cpp $(KESTREL_MAVLINK_TOOL_SRCS) \
  $(wildcard tools/kestrel-mavlink/*.hpp) $(MAVLINK_FUZZ_DEPS)
	@mkdir -p $(@D)
	@echo "  FUZZCXX $@"
	@$(FUZZ_CXX) $(MAVLINK_FUZZ_FLAGS) -fsanitize=fuzzer,address,undefined -o $@ tools/kestrel-mavlink/fuzz/FuzzJson.cpp \
	  $(KESTREL_MAVLINK_TOOL_SRCS) $(MAVLINK_CODEC_SRCS)

.PHONY: fuzz-kestrel-mavlink
fuzz-kestrel-mavlink: $(KESTREL_MAVLINK_FUZZ_BIN) $(BUILD)/kestrel-mavlink
	@mkdir -p build/fuzz/kestrel_mavlink_seeds build/fuzz/kestrel_mavlink_corpus
	@$(BUILD)/kestrel-mavlink sample | split -l 1 - build/fuzz/kestrel_mavlink_seeds/line_
	$(KESTREL_MAVLINK_FUZZ_BIN) -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 -max_len=4096 \
	  -artifact_prefix=build/fuzz/kestrel-mavlink- build/fuzz/kestrel_mavlink_corpus build/fuzz/kestrel_mavlink_seeds
