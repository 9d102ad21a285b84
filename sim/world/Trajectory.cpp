// SPDX-License-Identifier: MIT
#include "sim/world/Trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sim::world {
namespace {

constexpr double kTwoPi = 6.283185307179586;

// Unit horizontal vector to the right of a horizontal direction (NED: right of north is east).
Eigen::Vector3f rightOf(const Eigen::Vector3f& dir_ned) {
    Eigen::Vector3f h(dir_ned.x(), dir_ned.y(), 0.0f);
    if (h.norm() < 1e-6f) h = Eigen::Vector3f::UnitX();
    h.normalize();
    return Eigen::Vector3f(-h.y(), h.x(), 0.0f);
}

}  // namespace

Trajectory Trajectory::constantVelocity(const Eigen::Vector3f& p0_ned, const Eigen::Vector3f& v_ned) {
    Trajectory t;
    t.m_kind = Kind::kConstantVelocity;
    t.m_p0 = p0_ned;
    t.m_v = v_ned;
    return t;
}

Trajectory Trajectory::waypoints(const std::vector<Eigen::Vector3f>& points_ned, float speed_mps,
                                 bool loop) {
    if (points_ned.empty() || speed_mps <= 0.0f) {
        throw std::invalid_argument("waypoints: need at least one point and a positive speed");
    }
    Trajectory t;
    t.m_kind = Kind::kWaypoints;
    t.m_points = points_ned;
    t.m_speed_mps = speed_mps;
    t.m_clockwise_or_loop = loop;
    if (loop) t.m_points.push_back(points_ned.front());
    t.m_cumulative_m.push_back(0.0f);
    for (size_t i = 1; i < t.m_points.size(); ++i) {
        t.m_cumulative_m.push_back(t.m_cumulative_m.back() + (t.m_points[i] - t.m_points[i - 1]).norm());
    }
    t.m_p0 = t.m_points.front();
    return t;
}

Trajectory Trajectory::orbit(const Eigen::Vector3f& centre_ned, float radius_m, float speed_mps,
                             bool clockwise, float phase_rad) {
    if (radius_m <= 0.0f) throw std::invalid_argument("orbit: radius must be positive");
    Trajectory t;
    t.m_kind = Kind::kOrbit;
    t.m_p0 = centre_ned;
    t.m_radius_m = radius_m;
    t.m_speed_mps = speed_mps;
    t.m_clockwise_or_loop = clockwise;
    t.m_phase_rad = phase_rad;
    return t;
}

Trajectory Trajectory::hover(const Eigen::Vector3f& p_ned, float bob_amplitude_m, float bob_period_s) {
    Trajectory t;
    t.m_kind = Kind::kHover;
    t.m_p0 = p_ned;
    t.m_amplitude_m = bob_amplitude_m;
    t.m_period_s = std::max(bob_period_s, 0.1f);
    return t;
}

Trajectory Trajectory::collisionCourse(const CollisionCourseSpec& s) {
    if (s.closing_speed_mps <= 0.0f || s.time_to_impact_s <= 0.0f || s.miss_distance_m < 0.0f) {
        throw std::invalid_argument("collisionCourse: closing speed and time must be positive");
    }
    // Line of sight from the ally to the enemy's point of approach.
    Eigen::Vector3f track(s.ally_v_ned.x(), s.ally_v_ned.y(), 0.0f);
    const float track_yaw = track.norm() > 0.1f ? std::atan2(track.y(), track.x()) : 0.0f;
    const float az = track_yaw + s.approach_azimuth_rad;
    const float el = s.approach_elevation_rad;
    const Eigen::Vector3f los(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), -std::sin(el));
    // Miss direction: perpendicular to the line of sight, turned about it by miss_angle_rad from
    // the ally's right (right = east of a north line of sight).
    const Eigen::Vector3f right = rightOf(los);
    const Eigen::Vector3f up = right.cross(los);  // NED: right x line of sight points up (-z)
    const Eigen::Vector3f miss = s.miss_distance_m *
        (std::cos(s.miss_angle_rad) * right + std::sin(s.miss_angle_rad) * up);
    // Relative motion r(t) = r0 + v_rel t with v_rel = -closing * los ends at r(T) = miss, the
    // closest approach because miss is perpendicular to v_rel.
    const Eigen::Vector3f v_rel = -s.closing_speed_mps * los;
    const Eigen::Vector3f r0 = miss - v_rel * s.time_to_impact_s;
    return constantVelocity(s.ally_p0_ned + r0, s.ally_v_ned + v_rel);
}

Trajectory Trajectory::weave(const Eigen::Vector3f& p0_ned, const Eigen::Vector3f& v_ned,
                             float amplitude_m, float period_s, float vertical_amplitude_m) {
    if (period_s <= 0.0f) throw std::invalid_argument("weave: period must be positive");
    Trajectory t;
    t.m_kind = Kind::kWeave;
    t.m_p0 = p0_ned;
    t.m_v = v_ned;
    t.m_amplitude_m = amplitude_m;
    t.m_vertical_m = vertical_amplitude_m;
    t.m_period_s = period_s;
    return t;
}

Eigen::Vector3f Trajectory::waypointPosition(double t_s, Eigen::Vector3f* v_out) const {
    const double total = m_cumulative_m.back();
    double s = m_speed_mps * std::max(t_s, 0.0);
    bool stopped = false;
    if (m_clockwise_or_loop && total > 0.0) {
        s = std::fmod(s, total);
    } else if (s >= total) {
        s = total;
        stopped = true;
    }
    // First leg whose end lies beyond s.
    const auto it = std::upper_bound(m_cumulative_m.begin(), m_cumulative_m.end(), static_cast<float>(s));
    size_t i = static_cast<size_t>(std::distance(m_cumulative_m.begin(), it));
    if (i == 0) i = 1;
    if (i >= m_points.size() || m_points.size() == 1) {
        if (v_out) *v_out = Eigen::Vector3f::Zero();
        return m_points.back();
    }
    const Eigen::Vector3f a = m_points[i - 1];
    const Eigen::Vector3f b = m_points[i];
    const float len = m_cumulative_m[i] - m_cumulative_m[i - 1];
    const float f = len > 0.0f ? static_cast<float>((s - m_cumulative_m[i - 1]) / len) : 1.0f;
    if (v_out) *v_out = (stopped || len <= 0.0f) ? Eigen::Vector3f::Zero() : Eigen::Vector3f((b - a) / len * m_speed_mps);
    return a + f * (b - a);
}

Eigen::Vector3f Trajectory::orbitPosition(double t_s, Eigen::Vector3f* v_out) const {
    const double sign = m_clockwise_or_loop ? 1.0 : -1.0;  // clockwise from above = north to east
    const double w = sign * m_speed_mps / m_radius_m;
    const double ang = m_phase_rad + w * t_s;
    const auto c = static_cast<float>(std::cos(ang));
    const auto s = static_cast<float>(std::sin(ang));
    if (v_out) *v_out = Eigen::Vector3f(-s, c, 0.0f) * static_cast<float>(w * m_radius_m);
    return m_p0 + m_radius_m * Eigen::Vector3f(c, s, 0.0f);
}

Eigen::Vector3f Trajectory::weavePosition(double t_s, Eigen::Vector3f* v_out) const {
    const Eigen::Vector3f side = rightOf(m_v);
    const double w = kTwoPi / m_period_s;
    const auto s1 = static_cast<float>(std::sin(w * t_s));
    const auto c1 = static_cast<float>(std::cos(w * t_s));
    const auto s2 = static_cast<float>(std::sin(2.0 * w * t_s));
    const auto c2 = static_cast<float>(std::cos(2.0 * w * t_s));
    const auto wf = static_cast<float>(w);
    if (v_out) {
        *v_out = m_v + side * (m_amplitude_m * wf * c1) +
                 Eigen::Vector3f::UnitZ() * (m_vertical_m * 2.0f * wf * c2);
    }
    return m_p0 + m_v * static_cast<float>(t_s) + side * (m_amplitude_m * s1) +
           Eigen::Vector3f::UnitZ() * (m_vertical_m * s2);
}

Eigen::Vector3f Trajectory::position(double t_s) const {
    switch (m_kind) {
        case Kind::kConstantVelocity: return m_p0 + m_v * static_cast<float>(t_s);
        case Kind::kWaypoints: return waypointPosition(t_s, nullptr);
        case Kind::kOrbit: return orbitPosition(t_s, nullptr);
        case Kind::kWeave: return weavePosition(t_s, nullptr);
        case Kind::kHover: break;
    }
    const double bob = std::sin(kTwoPi * t_s / m_period_s);
    return m_p0 + Eigen::Vector3f::UnitZ() * static_cast<float>(m_amplitude_m * bob);
}

Eigen::Vector3f Trajectory::velocity(double t_s) const {
    Eigen::Vector3f v = Eigen::Vector3f::Zero();
    switch (m_kind) {
        case Kind::kConstantVelocity: return m_v;
        case Kind::kWaypoints: waypointPosition(t_s, &v); return v;
        case Kind::kOrbit: orbitPosition(t_s, &v); return v;
        case Kind::kWeave: weavePosition(t_s, &v); return v;
        case Kind::kHover: break;
    }
    const double w = kTwoPi / m_period_s;
    return Eigen::Vector3f::UnitZ() * static_cast<float>(m_amplitude_m * w * std::cos(w * t_s));
}

}  // namespace sim::world
