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
