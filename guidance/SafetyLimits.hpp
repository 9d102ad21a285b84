// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "guidance/GuidanceLaw.hpp"
#include "guidance/Params.hpp"

namespace guidance {

// Which limits changed a setpoint (bits); every clamp is reported, none is silent.
enum LimitFlag : uint8_t {
    kLimitSpeed = 1u << 0,
    kLimitAccel = 1u << 1,
    kLimitFloor = 1u << 2,
    kLimitCeiling = 1u << 3,
    kLimitFence = 1u << 4,
    kLimitNonFinite = 1u << 5,
};
constexpr size_t kLimitFlagCount = 6;

// v_to, moved back toward v_from until it differs from it by at most step_max (the rate step
// of an acceleration limit; a NaN step passes unchanged, for the caller to catch). V is a
// fixed-size vector: the whole velocity, or its horizontal part.
template <typename V>
inline V stepToward(const V& v_from, const V& v_to, float step_max,
                    bool* limited = nullptr) noexcept {
    const V step = v_to - v_from;
    const float step_len = step.norm();
    if (!(step_len > step_max)) return v_to;
    if (limited != nullptr) *limited = true;
    return v_from + step * (step_max / step_len);
}

// The last filter before any setpoint leaves: geofence box and altitude band (a setpoint may
// not reach a boundary sooner than lookahead_s, and points back inside once beyond it), then
// the vertical speed band (climb, descent; flagged as speed), the speed ball, then the
// acceleration (rate) limit against the previous setpoint. The band, the ball and the rate step
// are convex and the previous setpoint lies in both, so the result respects all three.
class SafetyLimits {
public:
    explicit SafetyLimits(const LimitParams& p) noexcept : m_p(p) {}

    // Start a fresh stream from the vehicle's current velocity (no step at engagement).
    void reset(const Vec3f& v_start_ned_mps) noexcept;
    // dt_s: time since the previous setpoint of this stream.
    Setpoint apply(const Setpoint& in, const Vec3f& p_ned_m, float dt_s, uint8_t& flags) noexcept;

    uint32_t count(size_t flag_index) const noexcept { return m_counts[flag_index]; }
    const Vec3f& last() const noexcept { return m_last; }

private:
    Vec3f boxLimit(const Vec3f& v, const Vec3f& p_ned_m, uint8_t& flags) const noexcept;
    // Into the speed band and ball; true when it had to move.
    bool speedLimit(Vec3f& v) const noexcept;

    LimitParams m_p;
    Vec3f m_last = Vec3f::Zero();
    uint32_t m_counts[kLimitFlagCount] = {};
};

}  // namespace guidance
