// SPDX-License-Identifier: MIT
// Mode encoding pinned to px4-mavlink-facts §1.1–1.3.
#include "sim/vehicle/Px4Modes.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using sim::NavState;

TEST_GROUP(Px4Modes){};

TEST(Px4Modes, CustomModeValuesFromTheFactsTable) {
    LONGS_EQUAL(196608, sim::customMode(NavState::kPosctl));
    LONGS_EQUAL(33816576, sim::customMode(NavState::kAutoTakeoff));
    LONGS_EQUAL(50593792, sim::customMode(NavState::kAutoLoiter));
    LONGS_EQUAL(67371008, sim::customMode(NavState::kAutoMission));
    LONGS_EQUAL(84148224, sim::customMode(NavState::kAutoRtl));
    LONGS_EQUAL(100925440, sim::customMode(NavState::kAutoLand));
    LONGS_EQUAL(393216, sim::customMode(NavState::kOffboard));
}

TEST(Px4Modes, BaseModeForMulticopterDisarmedAndArmed) {
    LONGS_EQUAL(81, sim::baseMode(NavState::kPosctl, false));
    LONGS_EQUAL(209, sim::baseMode(NavState::kPosctl, true));
    LONGS_EQUAL(29, sim::baseMode(NavState::kAutoMission, false));
    LONGS_EQUAL(157, sim::baseMode(NavState::kAutoLoiter, true));
    LONGS_EQUAL(17, sim::baseMode(NavState::kOffboard, false));
    LONGS_EQUAL(145, sim::baseMode(NavState::kOffboard, true));
}

TEST(Px4Modes, SystemStatus) {
    LONGS_EQUAL(3, sim::systemStatus(false, false));  // STANDBY
    LONGS_EQUAL(4, sim::systemStatus(true, false));   // ACTIVE
    LONGS_EQUAL(5, sim::systemStatus(true, true));    // CRITICAL while a failsafe holds
}

TEST(Px4Modes, DoSetModeMappingAndRejections) {
    NavState s;
    CHECK_TRUE(sim::navStateFromCommand(1, 6, 0, s));
    CHECK(s == NavState::kOffboard);
    CHECK_TRUE(sim::navStateFromCommand(129, 4, 3, s));
    CHECK(s == NavState::kAutoLoiter);
    CHECK_TRUE(sim::navStateFromCommand(1, 4, 0, s));  // sub 0 means AUTO.MISSION
    CHECK(s == NavState::kAutoMission);
    CHECK_FALSE(sim::navStateFromCommand(1, 4, 1, s));   // AUTO.READY: unsupported auto mode
    CHECK_FALSE(sim::navStateFromCommand(1, 4, 10, s));  // VTOL_TAKEOFF
    // Without the custom-mode flag the legacy path: AUTO flag means mission.
    CHECK_TRUE(sim::navStateFromCommand(4, 0, 0, s));
    CHECK(s == NavState::kAutoMission);
}
