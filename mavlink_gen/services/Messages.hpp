// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "mavlink/Messages.hpp"

// The messages kestrel itself originates, built in one place so their constants (component
// type, frame, mask) are stated once.
namespace mavlink_gen::services {

constexpr uint8_t kOwnCompId = 191;        // MAV_COMP_ID_ONBOARD_COMPUTER
constexpr uint8_t kMavTypeOnboardController = 18;
constexpr uint8_t kMavAutopilotInvalid = 8;
constexpr uint8_t kFrameLocalNed = 1;
// Velocity and absolute yaw; position, acceleration and yaw rate ignored (MAVSDK set_velocity_ned).
constexpr uint16_t kVelocityYawMask = 0x09C7;
constexpr uint16_t kCmdDoSetMode = 176;
constexpr uint8_t kBaseModeCustom = 1;
constexpr uint8_t kBaseModeArmed = 128;

inline Heartbeat companionHeartbeat(uint8_t system_status) noexcept {
    Heartbeat hb;
    hb.type = kMavTypeOnboardController;
    hb.autopilot = kMavAutopilotInvalid;
    hb.base_mode = 0;
    hb.custom_mode = 0;
    hb.system_status = system_status;
    hb.mavlink_version = 3;
    return hb;
}

inline SetPositionTargetLocalNed velocitySetpoint(uint32_t time_boot_ms, float vn_mps, float ve_mps, float vd_mps,
                                                  float yaw_rad, uint8_t target_sys, uint8_t target_comp) noexcept {
    SetPositionTargetLocalNed s;
    s.time_boot_ms = time_boot_ms;
    s.target_system = target_sys;
    s.target_component = target_comp;
    s.coordinate_frame = kFrameLocalNed;
    s.type_mask = kVelocityYawMask;
    s.vx = vn_mps;
    s.vy = ve_mps;
    s.vz = vd_mps;
    s.yaw = yaw_rad;
    return s;
}

// DO_SET_MODE as PX4 reads it: param1 = CUSTOM_MODE_ENABLED | (armed ? SAFETY_ARMED : 0).
inline CommandLong setModeCommand(uint8_t target_sys, uint8_t target_comp, bool armed, uint8_t main_mode,
                                  uint8_t sub_mode) noexcept {
    CommandLong c;
    c.target_system = target_sys;
    c.target_component = target_comp;
    c.command = kCmdDoSetMode;
    c.param1 = static_cast<float>(kBaseModeCustom | (armed ? kBaseModeArmed : 0));
    c.param2 = static_cast<float>(main_mode);
    c.param3 = static_cast<float>(sub_mode);
    return c;
}

// STATUSTEXT: up to 50 characters, NUL-padded, no terminator when all 50 are used.
inline Statustext statusText(uint8_t severity, const char* text) noexcept {
    Statustext st;
    st.severity = severity;
    size_t i = 0;
    for (; i < sizeof st.text && text[i] != '\0'; ++i) st.text[i] = text[i];
    return st;
}

}  // namespace mavlink_gen::services
