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
  mavlink_gen/test/SigningTest.cpp
mavlink_tests_PORTABLE := 1
