// SPDX-License-Identifier: MIT
#include "sim/scenario/WorldBuilder.hpp"

#include <cmath>

namespace sim::scenario {
namespace {
Eigen::Vector3f f3(const Eigen::Vector3d& v) { return v.cast<float>(); }
constexpr float kDeg = 3.14159265358979f / 180.0f;

world::SizeClass sizeOf(double span_m) {
    if (span_m < 0.3) return world::SizeClass::kSmall;
    if (span_m > 0.5) return world::SizeClass::kLarge;
    return world::SizeClass::kMedium;
}

world::Trajectory trajectoryOf(const TrajectorySpec& t, const Scenario& s) {
    using K = TrajectorySpec::Kind;
    switch (t.kind) {
        case K::kConstantVelocity: return world::Trajectory::constantVelocity(f3(t.start_ned_m), f3(t.velocity_ned_mps));
        case K::kWaypoints: {
            std::vector<Eigen::Vector3f> pts;
            for (const auto& p : t.points_ned_m) pts.push_back(f3(p));
            return world::Trajectory::waypoints(pts, static_cast<float>(t.speed_mps), t.loop);
        }
        case K::kOrbit:
            return world::Trajectory::orbit(f3(t.start_ned_m), static_cast<float>(t.radius_m),
                                            static_cast<float>(t.speed_mps), t.clockwise);
        case K::kHover:
            return world::Trajectory::hover(f3(t.start_ned_m), static_cast<float>(t.amplitude_m),
                                            static_cast<float>(t.period_s));
        case K::kWeave:
            return world::Trajectory::weave(f3(t.start_ned_m), f3(t.velocity_ned_mps), static_cast<float>(t.amplitude_m),
                                            static_cast<float>(t.period_s), static_cast<float>(t.vertical_m));
        case K::kCollision: {
            world::CollisionCourseSpec c;
            c.ally_p0_ned = f3(s.ally_start_ned_m);
            const Eigen::Vector3d leg = s.mission_ned_m.front() - s.ally_start_ned_m;
            c.ally_v_ned = leg.norm() > 1e-6 ? f3(leg.normalized() * s.cruise_speed_mps) : Eigen::Vector3f::Zero();
            c.closing_speed_mps = static_cast<float>(t.closing_speed_mps);
            c.miss_distance_m = static_cast<float>(t.miss_distance_m);
            c.time_to_impact_s = static_cast<float>(t.time_to_impact_s);
            c.approach_azimuth_rad = static_cast<float>(t.azimuth_deg) * kDeg;
            c.approach_elevation_rad = static_cast<float>(t.elevation_deg) * kDeg;
            c.miss_angle_rad = static_cast<float>(t.miss_angle_deg) * kDeg;
            return world::Trajectory::collisionCourse(c);
        }
    }
    return world::Trajectory::hover(Eigen::Vector3f::Zero());
}
}  // namespace

world::World buildWorld(const Scenario& s) {
    world::World w;
    for (const EnemySpec& e : s.enemies) w.enemies.emplace_back(sizeOf(e.span_m), trajectoryOf(e.trajectory, s));
    if (s.bird_count > 0) w.addBirds(s.seed * 7919u + 17u, s.bird_count, f3(s.bird_centre_ned_m), static_cast<float>(s.bird_radius_m));
    return w;
}

}  // namespace sim::scenario
