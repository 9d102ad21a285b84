// SPDX-License-Identifier: MIT
#include "sim/world/Bird.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace sim::world {
namespace {

constexpr float kTwoPi = 6.2831853f;

}  // namespace

Bird::Bird(const Spec& spec) : m_spec(spec) {
    std::mt19937 rng(spec.seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int k = 0; k < kTerms; ++k) {
        for (int axis = 0; axis < 3; ++axis) {
            // Periods of 4..20 s; vertical wander a third of the horizontal.
            const float period_s = 4.0f + 16.0f * unit(rng);
            const float scale = axis == 2 ? 0.33f : 1.0f;
            m_omega[k][axis] = kTwoPi / period_s;
            m_amp[k][axis] = spec.wander_m * scale * (0.3f + 0.7f * unit(rng)) / static_cast<float>(k + 1);
            m_phase[k][axis] = kTwoPi * unit(rng);
        }
    }
    m_flap_phase = kTwoPi * unit(rng);
    m_glide_phase = kTwoPi * unit(rng);
}

UavState Bird::state(double t_s) const {
    UavState s;
    s.p_ned = m_spec.p0_ned + m_spec.v_mean_ned * static_cast<float>(t_s);
    s.v_ned = m_spec.v_mean_ned;
    for (int k = 0; k < kTerms; ++k) {
        for (int axis = 0; axis < 3; ++axis) {
            const double arg = m_omega[k][axis] * t_s + m_phase[k][axis];
            // Starts exactly at p0: subtract the term's value at t = 0.
            s.p_ned[axis] += m_amp[k][axis] * static_cast<float>(std::sin(arg) - std::sin(m_phase[k][axis]));
            s.v_ned[axis] += m_amp[k][axis] * m_omega[k][axis] * static_cast<float>(std::cos(arg));
        }
    }
    const float speed_h = std::hypot(s.v_ned.x(), s.v_ned.y());
    const float yaw = std::atan2(s.v_ned.y(), s.v_ned.x());
    const float pitch = std::atan2(-s.v_ned.z(), std::max(speed_h, 1e-3f));
    s.q_body_to_ned = Eigen::AngleAxisf(yaw, Eigen::Vector3f::UnitZ()) *
                      Eigen::AngleAxisf(pitch, Eigen::Vector3f::UnitY());
    return s;
}

float Bird::wingAngle_rad(double t_s) const {
    // Flapping bouts: the beat's amplitude follows a slow cycle, clipped so that part of each
    // cycle is a glide with the wings held slightly up.
    const float bout = std::sin(static_cast<float>(0.7 * t_s) + m_glide_phase);
    const float gate = std::max(0.0f, std::min(1.0f, 1.5f * bout + 0.5f));
    const float beat = std::sin(kTwoPi * m_spec.flap_hz * static_cast<float>(t_s) + m_flap_phase);
    return 0.1f + gate * 0.6f * beat;
}

}  // namespace sim::world
