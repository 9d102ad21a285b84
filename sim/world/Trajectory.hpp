// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

namespace sim::world {

// Inputs of a collision course: the ally is assumed to keep its initial velocity, and the
// enemy's start and constant velocity are solved so that it passes the ally at exactly
// miss_distance_m, time_to_impact_s after the start, closing at closing_speed_mps.
struct CollisionCourseSpec {
    Eigen::Vector3f ally_p0_ned = Eigen::Vector3f::Zero();
    Eigen::Vector3f ally_v_ned = Eigen::Vector3f::Zero();
    float closing_speed_mps = 10.0f;
    float miss_distance_m = 0.0f;
    float time_to_impact_s = 10.0f;
    // Where the enemy comes from, seen from the ally: azimuth from the ally's horizontal track
    // (north when the ally hovers), positive to the right; elevation positive = above.
    float approach_azimuth_rad = 0.0f;
    float approach_elevation_rad = 0.0f;
    // Which side the enemy misses on, turning about the line of sight: 0 = passes to the ally's
    // right, +pi/2 = passes above.
    float miss_angle_rad = 0.0f;
};

// A scripted path in local NED, a pure function of time so that every run is repeatable.
class Trajectory {
public:
    enum class Kind : uint8_t { kConstantVelocity, kWaypoints, kOrbit, kHover, kWeave };

    static Trajectory constantVelocity(const Eigen::Vector3f& p0_ned, const Eigen::Vector3f& v_ned);
    // Flies the points in order at speed_mps; at the end it stops, or starts again if loop.
    static Trajectory waypoints(const std::vector<Eigen::Vector3f>& points_ned, float speed_mps,
                                bool loop);
    // Horizontal circle about centre_ned at its altitude; clockwise seen from above.
    static Trajectory orbit(const Eigen::Vector3f& centre_ned, float radius_m, float speed_mps,
                            bool clockwise, float phase_rad = 0.0f);
    // Holds p_ned, bobbing vertically by bob_amplitude_m with bob_period_s (0 = still).
    static Trajectory hover(const Eigen::Vector3f& p_ned, float bob_amplitude_m = 0.0f,
                            float bob_period_s = 4.0f);
    // Constant velocity solved from the spec (see CollisionCourseSpec).
    static Trajectory collisionCourse(const CollisionCourseSpec& spec);
    // Constant mean velocity with a sideways (horizontal, perpendicular) sinusoidal weave and an
    // optional vertical one at half the period.
    static Trajectory weave(const Eigen::Vector3f& p0_ned, const Eigen::Vector3f& v_ned,
                            float amplitude_m, float period_s, float vertical_amplitude_m = 0.0f);

    Kind kind() const { return m_kind; }
    Eigen::Vector3f position(double t_s) const;
    Eigen::Vector3f velocity(double t_s) const;

private:
    Trajectory() = default;
    Eigen::Vector3f waypointPosition(double t_s, Eigen::Vector3f* v_out) const;
    Eigen::Vector3f orbitPosition(double t_s, Eigen::Vector3f* v_out) const;
    Eigen::Vector3f weavePosition(double t_s, Eigen::Vector3f* v_out) const;

    Kind m_kind = Kind::kHover;
    Eigen::Vector3f m_p0 = Eigen::Vector3f::Zero();  // start, centre or hover point
    Eigen::Vector3f m_v = Eigen::Vector3f::Zero();   // mean velocity
    float m_speed_mps = 0.0f;
    float m_radius_m = 0.0f;      // orbit radius
    float m_amplitude_m = 0.0f;   // weave / bob amplitude
    float m_vertical_m = 0.0f;    // weave vertical amplitude
    float m_period_s = 1.0f;      // weave / bob period
    float m_phase_rad = 0.0f;
    bool m_clockwise_or_loop = false;
    std::vector<Eigen::Vector3f> m_points;
    std::vector<float> m_cumulative_m;  // path length at each point (and the closing leg if loop)
};

}  // namespace sim::world
