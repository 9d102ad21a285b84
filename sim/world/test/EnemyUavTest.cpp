// SPDX-License-Identifier: MIT
#include <cmath>

#include "sim/world/EnemyUav.hpp"
#include "sim/world/Frames.hpp"

#include "CppUTest/TestHarness.h"

using Eigen::Vector3f;
using sim::world::EnemyUav;
using sim::world::SizeClass;
using sim::world::Trajectory;

TEST_GROUP(EnemyUav) {};

TEST(EnemyUav, SizeClassesHaveTheirSpans) {
    // GIVEN each size class THEN its span is the 0.25 / 0.35 / 0.6 m
    DOUBLES_EQUAL(0.25, sim::world::spanOf(SizeClass::kSmall), 1e-6);
    DOUBLES_EQUAL(0.35, sim::world::spanOf(SizeClass::kMedium), 1e-6);
    DOUBLES_EQUAL(0.6, sim::world::spanOf(SizeClass::kLarge), 1e-6);
}

TEST(EnemyUav, HoverIsLevelAndHoldsItsRestYaw) {
    // GIVEN a hovering enemy with a rest yaw of 90 deg (facing east)
    const EnemyUav e(SizeClass::kMedium, Trajectory::hover(Vector3f(0, 0, -10)), 1.5707963f);
    const auto s = e.state(3.0);
    // THEN body z points down and body x points east
    const Vector3f z_b = s.q_body_to_ned * Vector3f::UnitZ();
    const Vector3f x_b = s.q_body_to_ned * Vector3f::UnitX();
    DOUBLES_EQUAL(1.0, z_b.z(), 1e-5);
    DOUBLES_EQUAL(1.0, x_b.y(), 1e-5);
}

TEST(EnemyUav, ForwardFlightTiltsTheNoseDownAlongTheTrack) {
    // GIVEN an enemy cruising north-east at 10 m/s
    const Vector3f v(7.0710678f, 7.0710678f, 0.0f);
    const EnemyUav e(SizeClass::kSmall, Trajectory::constantVelocity(Vector3f(0, 0, -10), v));
    const auto s = e.state(1.0);
    const Vector3f x_b = s.q_body_to_ned * Vector3f::UnitX();
    // THEN the nose points along the track and below the horizon (drag needs forward thrust)
    DOUBLES_EQUAL(std::atan2(v.y(), v.x()), std::atan2(x_b.y(), x_b.x()), 1e-4);
    CHECK(x_b.z() > 0.2f);
    CHECK(x_b.z() < 0.5f);
    DOUBLES_EQUAL(0.0, s.a_ned.norm(), 1e-4);
}

TEST(EnemyUav, TurningBanksIntoTheTurn) {
    // GIVEN a clockwise orbit (turning right)
    const EnemyUav e(SizeClass::kLarge, Trajectory::orbit(Vector3f(0, 0, -20), 10.0f, 8.0f, true));
    const auto s = e.state(2.0);
    const Vector3f y_b = s.q_body_to_ned * Vector3f::UnitY();
    // THEN the right wing is down (positive z) and the acceleration points to the centre
    CHECK(y_b.z() > 0.3f);
    CHECK(s.a_ned.dot(Vector3f(0, 0, -20) - s.p_ned) > 0.0f);
    DOUBLES_EQUAL(6.4, s.a_ned.norm(), 0.1);  // v^2 / r
}

TEST(EnemyUav, FixedAttitudeOverridesTheFlightAttitude) {
    // GIVEN a hovering enemy with a fixed attitude set THEN state() reports that attitude
    EnemyUav e(SizeClass::kMedium, Trajectory::hover(Vector3f(0, 0, -10)));
    e.has_fixed_attitude = true;
    e.fixed_q_body_to_ned = sim::world::quatFromEuler(0.3f, 0.2f, 0.1f);
    CHECK(e.state(0.0).q_body_to_ned.isApprox(e.fixed_q_body_to_ned));
}
