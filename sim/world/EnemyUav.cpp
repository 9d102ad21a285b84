// SPDX-License-Identifier: MIT
#include "sim/world/EnemyUav.hpp"

#include <cmath>

#include "sim/world/Frames.hpp"

namespace sim::world {
namespace {

// Linear drag per unit mass: about 20 degrees of tilt at a steady 10 m/s, like a small racer.
constexpr float kDragPerMass_1ps = 0.36f;
constexpr double kDiffHalfWindow_s = 0.25;

}  // namespace

Eigen::Quaternionf multirotorAttitude(const Eigen::Vector3f& v_ned, const Eigen::Vector3f& a_ned,
                                      float rest_yaw_rad) {
    // Specific thrust the rotors must produce: f = a + drag - g (g points down in NED).
    const Eigen::Vector3f thrust = a_ned + kDragPerMass_1ps * v_ned - Eigen::Vector3f(0.0f, 0.0f, kGravity_mps2);
    Eigen::Vector3f z_b = -thrust;
    if (z_b.z() < 0.1f) z_b.z() = 0.1f;  // never flies upside down, even for absurd scripts
    z_b.normalize();
    const float speed_h = std::hypot(v_ned.x(), v_ned.y());
    const float yaw = speed_h > 0.5f ? std::atan2(v_ned.y(), v_ned.x()) : rest_yaw_rad;
    const Eigen::Vector3f x_c(std::cos(yaw), std::sin(yaw), 0.0f);
    const Eigen::Vector3f y_b = z_b.cross(x_c).normalized();
    const Eigen::Vector3f x_b = y_b.cross(z_b);
    Eigen::Matrix3f r;
    r.col(0) = x_b;
    r.col(1) = y_b;
    r.col(2) = z_b;
    return Eigen::Quaternionf(r).normalized();
}

UavState EnemyUav::state(double t_s) const {
    UavState s;
    s.p_ned = m_trajectory.position(t_s);
    s.v_ned = m_trajectory.velocity(t_s);
    s.a_ned = (m_trajectory.velocity(t_s + kDiffHalfWindow_s) - m_trajectory.velocity(t_s - kDiffHalfWindow_s)) /
              static_cast<float>(2.0 * kDiffHalfWindow_s);
    s.q_body_to_ned = has_fixed_attitude ? fixed_q_body_to_ned : multirotorAttitude(s.v_ned, s.a_ned, m_rest_yaw_rad);
    return s;
}

}  // namespace sim::world
