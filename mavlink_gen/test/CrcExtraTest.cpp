// SPDX-License-Identifier: MIT
#include <cstring>

#include "CppUTest/TestHarness.h"
#include "mavlink/MessageTable.hpp"
#include "mavlink/Messages.hpp"
#include "mavlink_gen/Frame.hpp"

using namespace mavlink_gen;

namespace {

struct Official {
    const char* name;
    uint32_t id;
    uint8_t len;
    uint8_t min_len;
    uint8_t crc_extra;
};

// The values in the official generated C headers (px4-mavlink-facts 4.6), typed in by hand so the
// generator's CRC_EXTRA algorithm is checked against them, not against itself.
constexpr Official kOfficial[] = {
    {"HEARTBEAT", 0, 9, 9, 50},
    {"SYS_STATUS", 1, 43, 31, 124},
    {"SYSTEM_TIME", 2, 12, 12, 137},
    {"SET_MODE", 11, 6, 6, 89},
    {"PARAM_REQUEST_READ", 20, 20, 20, 214},
    {"PARAM_REQUEST_LIST", 21, 2, 2, 159},
    {"PARAM_VALUE", 22, 25, 25, 220},
    {"PARAM_SET", 23, 23, 23, 168},
    {"ATTITUDE", 30, 28, 28, 39},
    {"LOCAL_POSITION_NED", 32, 28, 28, 185},
    {"GLOBAL_POSITION_INT", 33, 28, 28, 104},
    {"MISSION_CURRENT", 42, 18, 2, 28},
    {"MISSION_COUNT", 44, 9, 4, 221},
    {"MISSION_ITEM_REACHED", 46, 2, 2, 11},
    {"MISSION_ACK", 47, 8, 3, 153},
    {"MISSION_REQUEST_INT", 51, 5, 4, 196},
    {"MISSION_ITEM_INT", 73, 38, 37, 38},
    {"COMMAND_LONG", 76, 33, 33, 152},
    {"COMMAND_ACK", 77, 10, 3, 143},
    {"SET_POSITION_TARGET_LOCAL_NED", 84, 53, 53, 143},
    {"POSITION_TARGET_LOCAL_NED", 85, 51, 51, 140},
    {"TIMESYNC", 111, 18, 16, 34},
    {"EXTENDED_SYS_STATE", 245, 2, 2, 130},
    {"STATUSTEXT", 253, 54, 51, 83},
    {"SETUP_SIGNING", 256, 42, 42, 71},
    {"CAMERA_TRACKING_IMAGE_STATUS", 275, 32, 31, 126},
};

}  // namespace

TEST_GROUP(CrcExtra){};

TEST(CrcExtra, EveryGeneratedMessageIsPinned) {
    // GIVEN the generated table  THEN it holds exactly the pinned messages, in id order
    LONGS_EQUAL(sizeof(kOfficial) / sizeof(kOfficial[0]), kMessageCount);
    for (size_t i = 0; i < kMessageCount; ++i) {
        STRCMP_EQUAL(kOfficial[i].name, kMessageTable[i].name);
        LONGS_EQUAL(kOfficial[i].id, kMessageTable[i].msgid);
    }
}

TEST(CrcExtra, TableMatchesOfficialValues) {
    for (const Official& o : kOfficial) {
        // WHEN looked up by id  THEN lengths and CRC_EXTRA are the official ones
        const MessageInfo* info = findMessage(o.id);
        CHECK_TEXT(info != nullptr, o.name);
        STRCMP_EQUAL(o.name, info->name);
        LONGS_EQUAL_TEXT(o.len, info->len, o.name);
        LONGS_EQUAL_TEXT(o.min_len, info->min_len, o.name);
        LONGS_EQUAL_TEXT(o.crc_extra, info->crc_extra, o.name);
    }
}

TEST(CrcExtra, StructConstantsMatchTable) {
    size_t seen = 0;
    forEachMessageType([&](auto msg) {
        using M = decltype(msg);
        const MessageInfo* info = findMessage(M::kMsgId);
        CHECK(info != nullptr);
        STRCMP_EQUAL(info->name, M::kName);
        LONGS_EQUAL(info->len, M::kLen);
        LONGS_EQUAL(info->min_len, M::kMinLen);
        LONGS_EQUAL(info->crc_extra, M::kCrcExtra);
        ++seen;
    });
    LONGS_EQUAL(kMessageCount, seen);
}

TEST(CrcExtra, UnknownIdIsNotFound) {
    POINTERS_EQUAL(nullptr, findMessage(3));
    POINTERS_EQUAL(nullptr, findMessage(0xFFFFFFu));
}

#include "mavlink_gen/test/CoreFlagsCheck.hpp"

TEST(CrcExtra, GeneratedCodeBuildsUnderCoreFlagsAndAgreesWithTheTable) {
    // GIVEN every message instantiated in a file built with the core's flags
    uint8_t scratch[kMaxFrameLen];
    const test::CoreFlagsTotals t = test::instantiateEverything(common::ByteSpan(scratch, sizeof(scratch)));
    // THEN it saw every message and field the metadata lists, and every full payload
    size_t fields = 0;
    size_t bytes = 0;
    for (const MessageInfo& m : kMessageTable) {
        fields += m.field_count;
        bytes += m.len;
    }
    LONGS_EQUAL(kMessageCount, t.messages);
    LONGS_EQUAL(fields, t.fields);
    LONGS_EQUAL(bytes, t.payload_bytes);
    CHECK(t.frame_bytes > 0);
    LONGS_EQUAL(520, t.last_enum_value);
}
