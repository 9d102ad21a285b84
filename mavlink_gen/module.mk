# mavlink_gen/: pinned MAVLink XML, the generator, and the codec (framing, CRC, signing).
# The generator writes C++ headers into $(BUILD)/gen/mavlink/ (never committed); every object
# waits for them (GENERATED is an order-only prerequisite of all compiles).
MAVLINK_XML := $(wildcard mavlink_gen/xml/*.xml)
MAVLINK_GEN_DIR := $(BUILD)/gen/mavlink
MAVLINK_GEN_HDRS := $(MAVLINK_GEN_DIR)/Enums.hpp $(MAVLINK_GEN_DIR)/Messages.hpp \
  $(MAVLINK_GEN_DIR)/MessageTable.hpp
GENERATED += $(MAVLINK_GEN_HDRS)

$(MAVLINK_GEN_HDRS) &: mavlink_gen/generate.py $(MAVLINK_XML)
	@echo "  GEN     $(MAVLINK_GEN_DIR)"
	@/usr/bin/python3 mavlink_gen/generate.py --out $(MAVLINK_GEN_DIR) mavlink_gen/xml/common.xml

MAVLINK_CODEC_SRCS := mavlink_gen/MessageLookup.cpp mavlink_gen/Encoder.cpp mavlink_gen/Parser.cpp \
  mavlink_gen/Sha256.cpp mavlink_gen/Signing.cpp
CORE_SRCS += $(MAVLINK_CODEC_SRCS)

TEST_SUITES += mavlink_tests
mavlink_tests_SRCS := test/TestMain.cpp mavlink_gen/test/CrcTest.cpp mavlink_gen/test/CrcExtraTest.cpp \
  mavlink_gen/test/RoundTripTest.cpp mavlink_gen/test/ParserTest.cpp mavlink_gen/test/Sha256Test.cpp \
  mavlink_gen/test/SigningTest.cpp mavlink_gen/test/CoreFlagsCheck.cpp
mavlink_tests_PORTABLE := 1
# Generated code must build under the core's strict flags; this one test file proves it.
$(BUILD)/obj/mavlink_gen/test/CoreFlagsCheck.o: FLAGS = $(CORE_FLAGS)

# libFuzzer over the parser and every unpack (clang++ 14, ASan + UBSan). Not a test suite: CI runs
# `make fuzz-mavlink [FUZZ_SECONDS=60]`; a crash or an invariant failure exits non-zero and leaves
# its input in build/fuzz/. The working corpus persists between runs; seeds are regenerated.
FUZZ_SECONDS ?= 60
FUZZ_CXX ?= clang++-14
MAVLINK_FUZZ_DIR := build/fuzz
MAVLINK_FUZZ_BIN := $(MAVLINK_FUZZ_DIR)/mavlink_parser_fuzz
MAVLINK_FUZZ_SEEDGEN := $(MAVLINK_FUZZ_DIR)/mavlink_make_seeds
MAVLINK_FUZZ_FLAGS := -std=c++17 -O1 -g -I. -I$(BUILD)/gen -Wall -Wextra -fno-sanitize-recover=undefined
MAVLINK_FUZZ_DEPS := $(MAVLINK_CODEC_SRCS) $(wildcard mavlink_gen/*.hpp) $(MAVLINK_GEN_HDRS)

$(MAVLINK_FUZZ_BIN): mavlink_gen/fuzz/FuzzParser.cpp $(MAVLINK_FUZZ_DEPS)
	@mkdir -p $(@D)
	@echo "  FUZZCXX $@"
	@$(FUZZ_CXX) $(MAVLINK_FUZZ_FLAGS) -fsanitize=fuzzer,address,undefined -o $@ mavlink_gen/fuzz/FuzzParser.cpp \
	  $(MAVLINK_CODEC_SRCS)

$(MAVLINK_FUZZ_SEEDGEN): mavlink_gen/fuzz/MakeSeeds.cpp $(MAVLINK_FUZZ_DEPS)
	@mkdir -p $(@D)
	@echo "  FUZZCXX $@"
	@$(FUZZ_CXX) $(MAVLINK_FUZZ_FLAGS) -fsanitize=address,undefined -o $@ mavlink_gen/fuzz/MakeSeeds.cpp \
	  $(MAVLINK_CODEC_SRCS)

.PHONY: fuzz-mavlink
fuzz-mavlink: $(MAVLINK_FUZZ_BIN) $(MAVLINK_FUZZ_SEEDGEN)
	@rm -rf $(MAVLINK_FUZZ_DIR)/mavlink_seeds
	@mkdir -p $(MAVLINK_FUZZ_DIR)/mavlink_seeds $(MAVLINK_FUZZ_DIR)/mavlink_corpus
	@$(MAVLINK_FUZZ_SEEDGEN) $(MAVLINK_FUZZ_DIR)/mavlink_seeds
	$(MAVLINK_FUZZ_BIN) -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 -max_len=2048 \
	  -artifact_prefix=$(MAVLINK_FUZZ_DIR)/mavlink- $(MAVLINK_FUZZ_DIR)/mavlink_corpus $(MAVLINK_FUZZ_DIR)/mavlink_seeds

# Footprint and throughput numbers of the codec (host or, cross-built, on the Pi).
PROGRAMS += mavlink-bench
mavlink-bench_SRCS := mavlink_gen/bench/BenchMain.cpp
