// SPDX-License-Identifier: MIT
#include <cstring>
#include <type_traits>

#include "CppUTest/TestHarness.h"
#include "FieldFill.hpp"
#include "FrameCollector.hpp"
#include "mavlink/MessageTable.hpp"
#include "mavlink/Messages.hpp"
#include "mavlink_gen/Encoder.hpp"

using namespace mavlink_gen;
using mavlink_gen::test::FillChecker;
using mavlink_gen::test::Filler;
using mavlink_gen::test::FrameCollector;

namespace {

// Checks each field's packed bytes sit where the metadata table says, with the size it says.
struct OffsetChecker {
    const MessageInfo* info;
    const uint8_t* payload;
    int mismatches = 0;
    template <typename T>
    void operator()(const char* name, const T& v) {
        const FieldInfo* f = nullptr;
        for (size_t i = 0; i < info->field_count; ++i) {
            if (std::strcmp(info->fields[i].name, name) == 0) f = &info->fields[i];
        }
        if (f == nullptr) {
            ++mismatches;
            return;
        }
        const size_t count = f->array_len == 0 ? 1u : f->array_len;
        if (fieldTypeSize(f->type) * count != sizeof(T)) {
            ++mismatches;
            return;
        }
        uint8_t bytes[sizeof(T)];
        wire::put(bytes, v);
        if (std::memcmp(bytes, payload + f->offset, sizeof(T)) != 0) ++mismatches;
    }
};

}  // namespace

TEST_GROUP(RoundTrip){};

TEST(RoundTrip, EveryMessageSurvivesPackParseUnpack) {
    size_t messages = 0;
    forEachMessageType([&](auto msg) {
        using M = decltype(msg);
        // GIVEN every field (arrays too) set to a distinct non-zero value
        Filler fill;
        visitFields(msg, fill);
        // WHEN framed, parsed and unpacked
        uint8_t frame[kMaxFrameLen];
        const size_t n = encodeMessage(common::ByteSpan(frame, sizeof(frame)), FrameHeader{7, 42, 191}, msg);
        CHECK_TEXT(n > 0, M::kName);
        Parser parser;
        FrameCollector sink;
        parser.push(common::ConstByteSpan(frame, n), sink);
        LONGS_EQUAL_TEXT(1, sink.frames.size(), M::kName);
        const FrameView f = sink.view(0);
        CHECK_TEXT(f.crc_checked, M::kName);
        LONGS_EQUAL(M::kMsgId, f.msgid);
        LONGS_EQUAL(7, f.seq);
        LONGS_EQUAL(42, f.sysid);
        LONGS_EQUAL(191, f.compid);
        M out;
        unpack(f.payload.data(), f.payload.size(), out);
        // THEN every field is back
        FillChecker check;
        visitFields(out, check);
        LONGS_EQUAL_TEXT(0, check.mismatches, check.first_bad != nullptr ? check.first_bad : M::kName);
        ++messages;
    });
    LONGS_EQUAL(kMessageCount, messages);
}

TEST(RoundTrip, PackedFieldsSitAtTheirTableOffsets) {
    forEachMessageType([&](auto msg) {
        using M = decltype(msg);
        Filler fill;
        visitFields(msg, fill);
        uint8_t payload[M::kLen];
        LONGS_EQUAL(M::kLen, pack(msg, payload));
        OffsetChecker check{findMessage(M::kMsgId), payload};
        visitFields(msg, check);
        LONGS_EQUAL_TEXT(0, check.mismatches, M::kName);
    });
}

TEST(RoundTrip, WireOrderIsBySizeThenExtensions) {
    // GIVEN SYS_STATUS: uint32 fields first, then uint16/int16, then int8, then the extensions
    const MessageInfo* info = findMessage(SysStatus::kMsgId);
    LONGS_EQUAL(0, info->fields[0].offset);    // onboard_control_sensors_present
    LONGS_EQUAL(30, info->fields[6].offset);   // battery_remaining, the only 1-byte base field
    LONGS_EQUAL(31, info->fields[13].offset);  // first extension follows min_len
    CHECK(info->fields[13].extension);
}

TEST_GROUP(Trimming){};

TEST(Trimming, TrailingZerosAreCutButOneByteStays) {
    // GIVEN an all-zero HEARTBEAT (version 0 too)
    Heartbeat hb;
    hb.mavlink_version = 0;
    uint8_t frame[kMaxFrameLen];
    // WHEN framed  THEN one payload byte is sent
    const size_t n = encodeMessage(common::ByteSpan(frame, sizeof(frame)), FrameHeader{}, hb);
    LONGS_EQUAL(kHeaderLenV2 + 1 + kChecksumLen, n);
    LONGS_EQUAL(1, frame[1]);
}

TEST(Trimming, ZeroExtensionsAndTrailingBaseFieldsAreCutAndZeroFilledBack) {
    // GIVEN a SYS_STATUS whose only non-zero field is the first one
    SysStatus s;
    s.onboard_control_sensors_present = 0x01020304u;
    uint8_t frame[kMaxFrameLen];
    const size_t n = encodeMessage(common::ByteSpan(frame, sizeof(frame)), FrameHeader{}, s);
    // THEN the payload stops after its last non-zero byte (offset 3, little-endian)
    LONGS_EQUAL(4, frame[1]);
    LONGS_EQUAL(kHeaderLenV2 + 4 + kChecksumLen, n);
    // WHEN parsed and unpacked into a struct full of junk
    Parser parser;
    FrameCollector sink;
    parser.push(common::ConstByteSpan(frame, n), sink);
    LONGS_EQUAL(1, sink.frames.size());
    SysStatus out;
    Filler fill;
    visitFields(out, fill);
    const FrameView f = sink.view(0);
    unpack(f.payload.data(), f.payload.size(), out);
    // THEN the sent field is back and every trimmed one reads zero
    LONGS_EQUAL(0x01020304u, out.onboard_control_sensors_present);
    LONGS_EQUAL(0, out.onboard_control_sensors_enabled);
    LONGS_EQUAL(0, out.battery_remaining);
    LONGS_EQUAL(0, out.onboard_control_sensors_health_extended);
}

TEST(Trimming, ZeroInsideThePayloadIsKept) {
    // GIVEN a COMMAND_ACK with a zero result but a non-zero extension after it
    CommandAck ack;
    ack.command = 176;
    ack.target_component = 5;
    uint8_t frame[kMaxFrameLen];
    encodeMessage(common::ByteSpan(frame, sizeof(frame)), FrameHeader{}, ack);
    // THEN the payload runs to the last extension byte (offset 9)
    LONGS_EQUAL(10, frame[1]);
}
