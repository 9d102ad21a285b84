// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

// PX4's modes as a ground station sees them in HEARTBEAT (px4-mavlink-facts §1.1–1.2).
namespace sim {

enum class NavState : uint8_t {
    kPosctl,       // Position mode: holds position (also the offboard-loss failsafe, COM_OBL_RC_ACT=0)
    kAutoTakeoff,
    kAutoLoiter,   // "Hold"
    kAutoMission,
    kAutoRtl,
    kAutoLand,
    kOffboard,
};

struct Px4Mode {
    uint8_t main_mode;
    uint8_t sub_mode;
};

constexpr uint8_t kMainPosctl = 3;
constexpr uint8_t kMainAuto = 4;
constexpr uint8_t kMainOffboard = 6;
constexpr uint8_t kSubAutoReady = 1;
constexpr uint8_t kSubAutoTakeoff = 2;
constexpr uint8_t kSubAutoLoiter = 3;
constexpr uint8_t kSubAutoMission = 4;
constexpr uint8_t kSubAutoRtl = 5;
constexpr uint8_t kSubAutoLand = 6;

constexpr Px4Mode px4Mode(NavState s) {
    switch (s) {
        case NavState::kPosctl: return {kMainPosctl, 0};
        case NavState::kAutoTakeoff: return {kMainAuto, kSubAutoTakeoff};
        case NavState::kAutoLoiter: return {kMainAuto, kSubAutoLoiter};
        case NavState::kAutoMission: return {kMainAuto, kSubAutoMission};
        case NavState::kAutoRtl: return {kMainAuto, kSubAutoRtl};
        case NavState::kAutoLand: return {kMainAuto, kSubAutoLand};
        case NavState::kOffboard: return {kMainOffboard, 0};
    }
    return {0, 0};
}

// custom_mode = (main << 16) | (sub << 24): little-endian bytes 2 and 3 of PX4's union.
constexpr uint32_t customMode(NavState s) {
    const Px4Mode m = px4Mode(s);
    return (uint32_t{m.main_mode} << 16) | (uint32_t{m.sub_mode} << 24);
}

// base_mode from the multicopter control-mode flags: CUSTOM_MODE_ENABLED always, SAFETY_ARMED
// when armed, MANUAL_INPUT+STABILIZE in Position mode, AUTO+GUIDED+STABILIZE in AUTO.*, and
// only the custom flag in Offboard (no attitude flag from the setpoint kinds we honour).
constexpr uint8_t baseMode(NavState s, bool armed) {
    uint8_t b = 1;  // MAV_MODE_FLAG_CUSTOM_MODE_ENABLED
    switch (s) {
        case NavState::kPosctl: b |= 64 | 16; break;
        case NavState::kOffboard: b |= 16; break;
        default: b |= 4 | 16 | 8; break;
    }
    if (armed) b |= 128;
    return b;
}

// MAV_STATE: ACTIVE when armed (CRITICAL while a failsafe holds), STANDBY when disarmed.
constexpr uint8_t systemStatus(bool armed, bool failsafe) { return armed ? (failsafe ? 5 : 4) : 3; }

const char* navStateName(NavState s);

// Maps DO_SET_MODE's (base_mode, main, sub) to a nav state as PX4's Commander does; false when
// PX4 would refuse the mode ("Unsupported auto mode" and any main mode we do not fly).
bool navStateFromCommand(uint8_t base_mode, uint8_t main_mode, uint8_t sub_mode, NavState& out);

}  // namespace sim
