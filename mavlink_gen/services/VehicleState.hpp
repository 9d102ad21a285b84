// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "mavlink_gen/Frame.hpp"

namespace mavlink_gen::services {

// The latest value of each telemetry stream kestrel needs, with the time it arrived so every
// consumer can ask how old it is. Plain floats in the units of the wire (SI, NED, radians).
struct Attitude {
    float roll_rad = 0, pitch_rad = 0, yaw_rad = 0;
    float rollspeed_rps = 0, pitchspeed_rps = 0, yawspeed_rps = 0;
};
struct LocalPosition {
    float x_m = 0, y_m = 0, z_m = 0;        // NED from the EKF origin
    float vx_mps = 0, vy_mps = 0, vz_mps = 0;
};
struct GlobalPosition {
    int32_t lat_e7 = 0, lon_e7 = 0;
    float alt_amsl_m = 0, relative_alt_m = 0;
    float heading_rad = 0;
};
struct ExtendedState {
    uint8_t landed_state = 0;  // MAV_LANDED_STATE: 1 on ground, 2 in air, 3 takeoff, 4 landing
    uint8_t vtol_state = 0;
};
struct PositionTarget {
    float vx_mps = 0, vy_mps = 0, vz_mps = 0, yaw_rad = 0;
    uint16_t type_mask = 0;
};

template <typename T>
struct Stamped {
    T value;
    uint64_t rx_us = 0;
    bool valid = false;
    // Microseconds since it arrived; UINT64_MAX when never received.
    uint64_t ageUs(uint64_t now_us) const noexcept { return valid ? now_us - rx_us : UINT64_MAX; }
};

class VehicleState {
public:
    explicit VehicleState(uint8_t autopilot_sysid = 1) noexcept : m_sysid(autopilot_sysid) {}
    // Returns true when the frame updated a stream.
    bool onFrame(const FrameView& f, uint64_t now_us) noexcept;

    const Stamped<Attitude>& attitude() const noexcept { return m_attitude; }
    const Stamped<LocalPosition>& local() const noexcept { return m_local; }
    const Stamped<GlobalPosition>& global() const noexcept { return m_global; }
    const Stamped<ExtendedState>& extended() const noexcept { return m_extended; }
    const Stamped<PositionTarget>& target() const noexcept { return m_target; }
    bool landed() const noexcept { return !m_extended.valid || m_extended.value.landed_state == 1; }

private:
    uint8_t m_sysid;
    Stamped<Attitude> m_attitude;
    Stamped<LocalPosition> m_local;
    Stamped<GlobalPosition> m_global;
    Stamped<ExtendedState> m_extended;
    Stamped<PositionTarget> m_target;
};

}  // namespace mavlink_gen::services
