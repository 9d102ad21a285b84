// SPDX-License-Identifier: MIT
#include <cstring>

#include "CppUTest/TestHarness.h"
#include "mavlink/Enums.hpp"
#include "mavlink/Messages.hpp"
#include "mavlink_gen/Crc.hpp"
#include "mavlink_gen/Encoder.hpp"

using namespace mavlink_gen;

TEST_GROUP(Crc){};

TEST(Crc, CheckValueOfMcrf4xx) {
    // GIVEN the standard check input  WHEN accumulated  THEN the CRC-16/MCRF4XX check value
    const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    LONGS_EQUAL(0x6F91, crcAccumulate(text, sizeof(text), kCrcInit));
}

TEST(Crc, HeartbeatWorkedFrameIsByteExact) {
    // GIVEN the worked HEARTBEAT of the facts sheet (quad, PX4, base_mode 81, POSCTL, STANDBY)
    Heartbeat hb;
    hb.type = raw(MavType::kQuadrotor);
    hb.autopilot = raw(MavAutopilot::kPx4);
    hb.base_mode = static_cast<uint8_t>(raw(MavModeFlag::kCustomModeEnabled) | raw(MavModeFlag::kStabilizeEnabled) |
                                        raw(MavModeFlag::kManualInputEnabled));
    hb.custom_mode = 0x00030000u;
    hb.system_status = raw(MavState::kStandby);
    // WHEN framed from 1/1 with seq 0
    uint8_t out[kMaxFrameLen];
    const size_t n = encodeMessage(common::ByteSpan(out, sizeof(out)), FrameHeader{0, 1, 1}, hb);
    // THEN every byte matches, mavlink_version 3 included
    const uint8_t expected[] = {0xfd, 0x09, 0x00, 0x00, 0x00, 0x01, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00,
                                0x03, 0x00, 0x02, 0x0c, 0x51, 0x03, 0x03, 0xce, 0x72};
    LONGS_EQUAL(sizeof(expected), n);
    MEMCMP_EQUAL(expected, out, sizeof(expected));
}

TEST(Crc, VelocitySetpointWorkedFrameHasFactsCrc) {
    // GIVEN the worked SET_POSITION_TARGET_LOCAL_NED (t = 1000 ms, vx = 1, mask 0x09C7, frame 1)
    SetPositionTargetLocalNed sp;
    sp.time_boot_ms = 1000;
    sp.vx = 1.0f;
    sp.type_mask = 0x09C7;
    LONGS_EQUAL(0x09C7, raw(PositionTargetTypemask::kXIgnore) | raw(PositionTargetTypemask::kYIgnore) |
                            raw(PositionTargetTypemask::kZIgnore) | raw(PositionTargetTypemask::kAxIgnore) |
                            raw(PositionTargetTypemask::kAyIgnore) | raw(PositionTargetTypemask::kAzIgnore) |
                            raw(PositionTargetTypemask::kYawRateIgnore));
    sp.target_system = 1;
    sp.target_component = 1;
    sp.coordinate_frame = raw(MavFrame::kLocalNed);
    uint8_t out[kMaxFrameLen];
    // WHEN framed from 245/190 with seq 0
    const size_t n = encodeMessage(common::ByteSpan(out, sizeof(out)), FrameHeader{0, 245, 190}, sp);
    // THEN the frame is 65 bytes (not trimmed: the last byte is the frame) and ends in 18 68
    LONGS_EQUAL(65, n);
    LONGS_EQUAL(0x18, out[63]);
    LONGS_EQUAL(0x68, out[64]);
}
