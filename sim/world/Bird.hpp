// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

#include <Eigen/Geometry>

#include "sim/world/EnemyUav.hpp"

namespace sim::world {

// A bird: a distractor for the detector. It wanders about a mean velocity along a smooth path
// made of a few seeded sinusoids (random-walk-like but a pure function of time, so repeatable),
// and flaps its wings in bouts separated by glides.
class Bird {
public:
    struct Spec {
        Eigen::Vector3f p0_ned = Eigen::Vector3f::Zero();
        Eigen::Vector3f v_mean_ned = Eigen::Vector3f(6.0f, 0.0f, 0.0f);
        float wander_m = 8.0f;       // size of the wander about the mean path
        float wingspan_m = 0.6f;     // pigeon ~0.65 m, crow ~0.9 m, gull ~1.2 m
        float flap_hz = 5.0f;
        uint32_t seed = 1;
    };

    explicit Bird(const Spec& spec);

    const Spec& spec() const { return m_spec; }
    float wingspan_m() const { return m_spec.wingspan_m; }
    Eigen::Vector3f body_rgb = Eigen::Vector3f(0.22f, 0.2f, 0.19f);

    // Position, velocity and attitude (nose along the velocity, wings level) at t_s.
    UavState state(double t_s) const;
    // Wing dihedral angle at t_s, radians, positive = tips up.
    float wingAngle_rad(double t_s) const;

private:
    static constexpr int kTerms = 3;
    Spec m_spec;
    std::array<Eigen::Vector3f, kTerms> m_amp;
    std::array<Eigen::Vector3f, kTerms> m_omega;
    std::array<Eigen::Vector3f, kTerms> m_phase;
    float m_flap_phase = 0.0f;
    float m_glide_phase = 0.0f;
};

}  // namespace sim::world
