// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include <Eigen/Geometry>

#include "sim/world/Trajectory.hpp"

namespace sim::world {

// Size classes of enemy quadcopters: overall span (rotor tip to rotor tip, seen from the front).
enum class SizeClass : uint8_t { kSmall, kMedium, kLarge };

constexpr float spanOf(SizeClass c) {
    return c == SizeClass::kSmall ? 0.25f : (c == SizeClass::kLarge ? 0.6f : 0.35f);
}

// Kinematic state of a flying object at one instant.
struct UavState {
    Eigen::Vector3f p_ned = Eigen::Vector3f::Zero();
    Eigen::Vector3f v_ned = Eigen::Vector3f::Zero();
    Eigen::Vector3f a_ned = Eigen::Vector3f::Zero();
    Eigen::Quaternionf q_body_to_ned = Eigen::Quaternionf::Identity();
};

// The attitude a multirotor holds to fly with acceleration a_ned at velocity v_ned: its thrust
// (body -z) carries gravity, the acceleration and the drag, and its nose points along the
// horizontal track (or at rest_yaw_rad when slower than 0.5 m/s).
Eigen::Quaternionf multirotorAttitude(const Eigen::Vector3f& v_ned, const Eigen::Vector3f& a_ned,
                                      float rest_yaw_rad);

// An enemy quadcopter flying a scripted trajectory.
class EnemyUav {
public:
    EnemyUav(SizeClass size, const Trajectory& trajectory, float rest_yaw_rad = 0.0f)
        : m_size(size), m_trajectory(trajectory), m_rest_yaw_rad(rest_yaw_rad) {}

    SizeClass sizeClass() const { return m_size; }
    float span_m() const { return spanOf(m_size); }
    const Trajectory& trajectory() const { return m_trajectory; }
    // Body colour, linear RGB in [0, 1] (most quadcopters are dark grey or black).
    Eigen::Vector3f body_rgb = Eigen::Vector3f(0.12f, 0.12f, 0.13f);
    // Fixed attitude override (e.g. for dataset poses); used when has_fixed_attitude.
    bool has_fixed_attitude = false;
    Eigen::Quaternionf fixed_q_body_to_ned = Eigen::Quaternionf::Identity();

    // Position, velocity, acceleration (central difference over +-0.25 s, which also smooths the
    // corners of waypoint paths) and attitude at time t_s.
    UavState state(double t_s) const;

private:
    SizeClass m_size;
    Trajectory m_trajectory;
    float m_rest_yaw_rad;
};

}  // namespace sim::world
