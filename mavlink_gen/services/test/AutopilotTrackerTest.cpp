// SPDX-License-Identifier: MIT
#include "mavlink_gen/services/AutopilotTracker.hpp"
#include "mavlink_gen/services/VehicleState.hpp"
#include "mavlink_gen/services/test/Peer.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using mavlink_gen::services::AutopilotTracker;
using services_test::deliver;

namespace {
mavlink_gen::Heartbeat px4Heartbeat(bool armed, uint32_t custom_mode) {
    mavlink_gen::Heartbeat hb;
    hb.type = 2;
    hb.autopilot = 12;
    hb.base_mode = static_cast<uint8_t>(armed ? 157 : 29);
    hb.custom_mode = custom_mode;
    hb.system_status = armed ? 4 : 3;
    return hb;
}
}  // namespace

TEST_GROUP(AutopilotTracker) {
    AutopilotTracker tracker{1, 1};
    void beat(uint64_t t_us, bool armed = true, uint32_t mode = 0x04040000, uint8_t sys = 1, uint8_t comp = 1) {
        deliver(px4Heartbeat(armed, mode), sys, comp, [&](const mavlink_gen::FrameView& f) { tracker.onFrame(f, t_us); });
        tracker.update(t_us);
    }
};

TEST(AutopilotTracker, DecodesArmingAndPx4Mode) {
    beat(1000, true, 0x04040000);  // AUTO.MISSION
    const auto& s = tracker.status();
    CHECK_TRUE(s.link_ok);
    CHECK_TRUE(s.armed);
    LONGS_EQUAL(4, s.main_mode);
    LONGS_EQUAL(4, s.sub_mode);
    LONGS_EQUAL(12, s.autopilot);
    LONGS_EQUAL(4, s.system_status);
}

TEST(AutopilotTracker, LinkLostAfterThreeSecondsAndRegainedOnNextHeartbeat) {
    beat(0);
    tracker.update(3000000);
    CHECK_TRUE(tracker.status().link_ok);  // exactly 3 s: not yet
    tracker.update(3000001);
    CHECK_FALSE(tracker.status().link_ok);
    LONGS_EQUAL(1, tracker.linkLosses());
    beat(5000000);
    CHECK_TRUE(tracker.status().link_ok);
    LONGS_EQUAL(1, tracker.linkRegains());
}

TEST(AutopilotTracker, OtherComponentsHeartbeatsDoNotCount) {
    beat(0, true, 0x04040000, 1, 100);    // a camera on the same system
    beat(10, true, 0x04040000, 255, 190); // a ground station
    CHECK_FALSE(tracker.status().ever_seen);
}

TEST(AutopilotTracker, CountsModeChanges) {
    beat(0, true, 0x04040000);
    beat(1000000, true, 0x00060000);  // OFFBOARD
    beat(2000000, true, 0x00060000);
    LONGS_EQUAL(1, tracker.modeChanges());
    LONGS_EQUAL(6, tracker.status().main_mode);
}

TEST_GROUP(VehicleState){};

TEST(VehicleState, StreamsCarryTheirAge) {
    mavlink_gen::services::VehicleState state(1);
    CHECK(state.local().ageUs(5) == UINT64_MAX);
    mavlink_gen::LocalPositionNed l;
    l.x = 1.5f;
    l.vz = -0.5f;
    deliver(l, 1, 1, [&](const mavlink_gen::FrameView& f) { CHECK_TRUE(state.onFrame(f, 1000)); });
    DOUBLES_EQUAL(1.5, state.local().value.x_m, 1e-6);
    DOUBLES_EQUAL(-0.5, state.local().value.vz_mps, 1e-6);
    LONGS_EQUAL(4000, state.local().ageUs(5000));
    mavlink_gen::ExtendedSysState e;
    e.landed_state = 2;
    deliver(e, 1, 1, [&](const mavlink_gen::FrameView& f) { state.onFrame(f, 2000); });
    CHECK_FALSE(state.landed());
    // The same message from another system is not ours.
    l.x = 9.0f;
    deliver(l, 2, 1, [&](const mavlink_gen::FrameView& f) { CHECK_FALSE(state.onFrame(f, 3000)); });
    DOUBLES_EQUAL(1.5, state.local().value.x_m, 1e-6);
}
