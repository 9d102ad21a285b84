// SPDX-License-Identifier: MIT
#include "guidance/SafetyLimits.hpp"

#include <cmath>

namespace guidance {
namespace {

// Velocity bound on one axis so that position x stays within [lo, hi] for tau seconds.
float axisLimit(float v, float x, float lo, float hi, float tau, bool& hit_lo,
                bool& hit_hi) noexcept {
    const float v_min = (lo - x) / tau;
    const float v_max = (hi - x) / tau;
    if (v < v_min) {
        hit_lo = true;
        return v_min;
    }
    if (v > v_max) {
        hit_hi = true;
        return v_max;
    }
    return v;
}

}  // namespace

void SafetyLimits::reset(const Vec3f& v_start_ned_mps) noexcept {
    m_last = v_start_ned_mps.allFinite() ? v_start_ned_mps : Vec3f::Zero();
    (void)speedLimit(m_last);
}

bool SafetyLimits::speedLimit(Vec3f& v) const noexcept {
    bool limited = false;
    // NED: up is -z.
    if (v.z() < -m_p.climb_max_mps) {
        v.z() = -m_p.climb_max_mps;
        limited = true;
    } else if (v.z() > m_p.descent_max_mps) {
        v.z() = m_p.descent_max_mps;
        limited = true;
    }
    const float speed = v.norm();
    if (speed > m_p.speed_max_mps) {
        v *= m_p.speed_max_mps / speed;
        limited = true;
    }
    return limited;
}

Vec3f SafetyLimits::boxLimit(const Vec3f& v, const Vec3f& p_ned_m, uint8_t& flags) const noexcept {
    const float tau = m_p.lookahead_s;
    Vec3f out = v;
    bool lo = false;
    bool hi = false;
    out.x() =
        axisLimit(v.x(), p_ned_m.x(), m_p.fence_north_min_m, m_p.fence_north_max_m, tau, lo, hi);
    out.y() =
        axisLimit(v.y(), p_ned_m.y(), m_p.fence_east_min_m, m_p.fence_east_max_m, tau, lo, hi);
    if (lo || hi) flags |= kLimitFence;
    // Down axis: the band in "down" is [-ceiling, -floor].
    bool up_hit = false;
    bool down_hit = false;
    out.z() =
        axisLimit(v.z(), p_ned_m.z(), -m_p.alt_ceiling_m, -m_p.alt_floor_m, tau, up_hit, down_hit);
    if (up_hit) flags |= kLimitCeiling;
    if (down_hit) flags |= kLimitFloor;
    return out;
}

Setpoint SafetyLimits::apply(const Setpoint& in, const Vec3f& p_ned_m, float dt_s,
                             uint8_t& flags) noexcept {
    flags = 0;
    Setpoint out = in;
    if (!in.v_ned_mps.allFinite() || !std::isfinite(in.yaw_rad) || !p_ned_m.allFinite()) {
        // Nothing trustworthy to fly: brake toward a hover, within the rate limit below.
        flags |= kLimitNonFinite;
        out.v_ned_mps = Vec3f::Zero();
        if (!std::isfinite(in.yaw_rad)) out.yaw_rad = 0.0f;
    } else {
        out.v_ned_mps = boxLimit(in.v_ned_mps, p_ned_m, flags);
    }
    if (speedLimit(out.v_ned_mps)) flags |= kLimitSpeed;
    const float dt = (std::isfinite(dt_s) && dt_s > 0.0f) ? dt_s : 0.0f;
    bool rate_limited = false;
    out.v_ned_mps = stepToward(m_last, out.v_ned_mps, m_p.accel_max_mps2 * dt, &rate_limited);
    if (rate_limited) flags |= kLimitAccel;
    m_last = out.v_ned_mps;
    for (size_t i = 0; i < kLimitFlagCount; ++i) {
        if ((flags >> i) & 1u) ++m_counts[i];
    }
    return out;
}

}  // namespace guidance
