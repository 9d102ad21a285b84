// SPDX-License-Identifier: MIT
#include <cmath>

#include "sim/world/Trajectory.hpp"

#include "CppUTest/TestHarness.h"

using Eigen::Vector3f;
using sim::world::CollisionCourseSpec;
using sim::world::Trajectory;

namespace {

// Smallest ally-enemy distance over [0, 2T] sampled every millisecond, and when it happens.
void closestApproach(const Trajectory& enemy, const Vector3f& ally_p0, const Vector3f& ally_v,
                     double horizon_s, float& d_min, double& t_min) {
    d_min = 1e9f;
    t_min = 0.0;
    for (int i = 0; i <= static_cast<int>(horizon_s * 1000.0); ++i) {
        const double t = i / 1000.0;
        const float d = (enemy.position(t) - (ally_p0 + ally_v * static_cast<float>(t))).norm();
        if (d < d_min) {
            d_min = d;
            t_min = t;
        }
    }
}

}  // namespace

TEST_GROUP(Trajectory) {};

TEST(Trajectory, CollisionCourseMissesByTheChosenDistanceAtTheChosenTime) {
    // GIVEN an ally flying north-east at 5 m/s and a course with 2 m miss after 8 s at 12 m/s
    CollisionCourseSpec spec;
    spec.ally_p0_ned = Vector3f(10.0f, -4.0f, -20.0f);
    spec.ally_v_ned = Vector3f(3.0f, 4.0f, 0.0f);
    spec.closing_speed_mps = 12.0f;
    spec.miss_distance_m = 2.0f;
    spec.time_to_impact_s = 8.0f;
    const Trajectory enemy = Trajectory::collisionCourse(spec);
    // WHEN the closest approach is searched
    float d_min = 0.0f;
    double t_min = 0.0;
    closestApproach(enemy, spec.ally_p0_ned, spec.ally_v_ned, 16.0, d_min, t_min);
    // THEN it is 2 m at 8 s, and the two close at 12 m/s
    DOUBLES_EQUAL(2.0, d_min, 1e-3);
    DOUBLES_EQUAL(8.0, t_min, 2e-3);
    DOUBLES_EQUAL(12.0, (enemy.velocity(0.0) - spec.ally_v_ned).norm(), 1e-4);
}

TEST(Trajectory, HeadOnCourseStartsAheadOnTheTrackAndComesStraightBack) {
    // GIVEN an ally flying east at 4 m/s, zero miss, 10 m/s closing, 5 s to impact
    CollisionCourseSpec spec;
    spec.ally_v_ned = Vector3f(0.0f, 4.0f, 0.0f);
    spec.closing_speed_mps = 10.0f;
    spec.time_to_impact_s = 5.0f;
    const Trajectory enemy = Trajectory::collisionCourse(spec);
    // THEN the enemy starts 50 m east, at the ally's altitude, flying west at 6 m/s
    const Vector3f p0 = enemy.position(0.0);
    DOUBLES_EQUAL(0.0, p0.x(), 1e-4);
    DOUBLES_EQUAL(50.0, p0.y(), 1e-4);
    DOUBLES_EQUAL(0.0, p0.z(), 1e-4);
    DOUBLES_EQUAL(-6.0, enemy.velocity(1.0).y(), 1e-4);
    // AND it meets the ally at t = 5 s
    DOUBLES_EQUAL(0.0, (enemy.position(5.0) - spec.ally_v_ned * 5.0f).norm(), 1e-3);
}

TEST(Trajectory, MissAngleChoosesTheSideOfThePass) {
    // GIVEN a hovering ally facing north and a 3 m miss, once at angle 0 and once at +90 deg
    CollisionCourseSpec spec;
    spec.miss_distance_m = 3.0f;
    const Vector3f right_pass = Trajectory::collisionCourse(spec).position(spec.time_to_impact_s);
    spec.miss_angle_rad = 1.5707963f;
    const Vector3f above_pass = Trajectory::collisionCourse(spec).position(spec.time_to_impact_s);
    // THEN angle 0 passes 3 m east (right of north), +90 deg passes 3 m above (negative z)
    DOUBLES_EQUAL(3.0, right_pass.y(), 1e-3);
    DOUBLES_EQUAL(0.0, right_pass.z(), 1e-3);
    DOUBLES_EQUAL(-3.0, above_pass.z(), 1e-3);
    DOUBLES_EQUAL(0.0, above_pass.y(), 1e-3);
}

TEST(Trajectory, OrbitKeepsRadiusAndSpeedAndTurnsClockwise) {
    // GIVEN a clockwise 20 m orbit at 5 m/s starting north of the centre
    const Vector3f c(0.0f, 0.0f, -30.0f);
    const Trajectory orbit = Trajectory::orbit(c, 20.0f, 5.0f, true);
    for (int i = 0; i < 50; ++i) {
        const double t = i * 0.7;
        DOUBLES_EQUAL(20.0, (orbit.position(t) - c).norm(), 1e-3);
        DOUBLES_EQUAL(5.0, orbit.velocity(t).norm(), 1e-4);
    }
    // THEN seen from above it goes from north towards east
    CHECK(orbit.position(1.0).y() > 0.0f);
    DOUBLES_EQUAL(5.0, orbit.velocity(0.0).y(), 1e-4);
}

TEST(Trajectory, WaypointsAreReachedOnTimeAndTheLastOneHeld) {
    // GIVEN a 30 m north leg then a 40 m east leg flown at 10 m/s, no loop
    const Trajectory wp = Trajectory::waypoints(
        {Vector3f(0, 0, -10), Vector3f(30, 0, -10), Vector3f(30, 40, -10)}, 10.0f, false);
    // THEN the corner is reached at 3 s, the end at 7 s, where it stops
    DOUBLES_EQUAL(0.0, (wp.position(3.0) - Vector3f(30, 0, -10)).norm(), 1e-4);
    DOUBLES_EQUAL(0.0, (wp.position(5.0) - Vector3f(30, 20, -10)).norm(), 1e-4);
    DOUBLES_EQUAL(0.0, (wp.position(9.0) - Vector3f(30, 40, -10)).norm(), 1e-4);
    DOUBLES_EQUAL(10.0, wp.velocity(1.0).x(), 1e-4);
    DOUBLES_EQUAL(10.0, wp.velocity(4.0).y(), 1e-4);
    DOUBLES_EQUAL(0.0, wp.velocity(8.0).norm(), 1e-6);
}

TEST(Trajectory, LoopedWaypointsComeBackToTheStart) {
    // GIVEN a looped square of 4 x 10 m at 5 m/s (8 s per lap)
    const Trajectory wp = Trajectory::waypoints(
        {Vector3f(0, 0, -5), Vector3f(10, 0, -5), Vector3f(10, 10, -5), Vector3f(0, 10, -5)}, 5.0f, true);
    // THEN after one lap it is back at the start and after 1.5 laps at the opposite corner
    DOUBLES_EQUAL(0.0, (wp.position(8.0) - Vector3f(0, 0, -5)).norm(), 1e-3);
    DOUBLES_EQUAL(0.0, (wp.position(12.0) - Vector3f(10, 10, -5)).norm(), 1e-3);
    DOUBLES_EQUAL(-5.0, wp.velocity(7.0).y(), 1e-4);  // closing leg runs back to east 0
}

TEST(Trajectory, WeaveSwingsSidewaysAboutTheMeanTrack) {
    // GIVEN a weave north at 8 m/s with 3 m amplitude and a 4 s period
    const Trajectory w = Trajectory::weave(Vector3f(0, 0, -20), Vector3f(8, 0, 0), 3.0f, 4.0f);
    // THEN a quarter period in it is 3 m east of the mean track, half a period in back on it
    DOUBLES_EQUAL(8.0, w.position(1.0).x(), 1e-4);
    DOUBLES_EQUAL(3.0, w.position(1.0).y(), 1e-4);
    DOUBLES_EQUAL(0.0, w.position(2.0).y(), 1e-4);
    // AND its velocity is the derivative of its position
    const Vector3f fd = (w.position(0.501) - w.position(0.499)) / 0.002f;
    DOUBLES_EQUAL(0.0, (fd - w.velocity(0.5)).norm(), 1e-2);
}

TEST(Trajectory, HoverBobsAboutItsPoint) {
    // GIVEN a still hover and a 0.5 m / 4 s bob THEN the first never moves and the second is
    // 0.5 m up, at rest, a quarter period in
    const Trajectory still = Trajectory::hover(Vector3f(5, 6, -7));
    DOUBLES_EQUAL(0.0, (still.position(12.3) - Vector3f(5, 6, -7)).norm(), 1e-6);
    const Trajectory bob = Trajectory::hover(Vector3f(5, 6, -7), 0.5f, 4.0f);
    DOUBLES_EQUAL(-6.5, bob.position(1.0).z(), 1e-4);
    DOUBLES_EQUAL(0.0, bob.velocity(1.0).norm(), 1e-4);
}

TEST(Trajectory, ApproachFromAboveAndTheRightComesDownTheLineOfSight) {
    // GIVEN a hovering ally (track north) and an enemy coming from 30 deg right, 20 deg above
    CollisionCourseSpec spec;
    spec.approach_azimuth_rad = 0.5235988f;
    spec.approach_elevation_rad = 0.3490659f;
    spec.closing_speed_mps = 10.0f;
    spec.time_to_impact_s = 3.0f;
    const Vector3f p0 = Trajectory::collisionCourse(spec).position(0.0);
    // THEN it starts 30 m out on that line of sight: north-east of the ally and above it
    DOUBLES_EQUAL(30.0, p0.norm(), 1e-3);
    DOUBLES_EQUAL(-30.0 * std::sin(0.3490659), p0.z(), 1e-3);
    DOUBLES_EQUAL(0.5235988, std::atan2(p0.y(), p0.x()), 1e-5);
}
