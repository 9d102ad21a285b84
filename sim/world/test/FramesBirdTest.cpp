// SPDX-License-Identifier: MIT
#include <cmath>
#include <vector>

#include "sim/world/Bird.hpp"
#include "sim/world/Frames.hpp"
#include "sim/world/World.hpp"

#include "CppUTest/TestHarness.h"

using Eigen::Vector3f;
using sim::world::Bird;
using sim::world::cameraPoseFromVehicle;
using sim::world::degToRad;
using sim::world::quatFromEuler;

TEST_GROUP(Frames) {};

TEST(Frames, LevelCameraLooksAlongTheNoseWithRightAndDownMatchingTheBody) {
    // GIVEN a level vehicle facing east with a camera at zero mount pitch
    const auto pose = cameraPoseFromVehicle(Vector3f(1, 2, -3), quatFromEuler(0, 0, degToRad(90)), 0.0f);
    // THEN camera z is east, camera x (right) is south, camera y (down) is down
    CHECK(pose.r_cam_to_ned.col(2).isApprox(Vector3f(0, 1, 0), 1e-5f));
    CHECK(pose.r_cam_to_ned.col(0).isApprox(Vector3f(-1, 0, 0), 1e-5f));
    CHECK(pose.r_cam_to_ned.col(1).isApprox(Vector3f(0, 0, 1), 1e-5f));
    CHECK(pose.p_ned.isApprox(Vector3f(1, 2, -3)));
}

TEST(Frames, PositiveMountPitchTiltsTheOpticalAxisUp) {
    // GIVEN a level north-facing vehicle with the camera pitched up 20 deg
    const auto pose = cameraPoseFromVehicle(Vector3f::Zero(), quatFromEuler(0, 0, 0), degToRad(20));
    const Vector3f axis = pose.r_cam_to_ned.col(2);
    // THEN the optical axis points north and up (negative z) by 20 deg
    DOUBLES_EQUAL(std::sin(degToRad(20)), -axis.z(), 1e-5);
    DOUBLES_EQUAL(std::cos(degToRad(20)), axis.x(), 1e-5);
    DOUBLES_EQUAL(1.0, pose.r_cam_to_ned.determinant(), 1e-5);
}

TEST(Frames, BodyRatesAreExpressedInTheCameraFrame) {
    // GIVEN a yaw rate (about body z, down) with a level camera
    const auto pose = cameraPoseFromVehicle(Vector3f::Zero(), quatFromEuler(0, 0, 0), 0.0f, Vector3f(0, 0, 1));
    // THEN it is a rate about camera y (down)
    CHECK(pose.w_cam_radps.isApprox(Vector3f(0, 1, 0), 1e-5f));
}

TEST_GROUP(Bird) {};

TEST(Bird, SameSeedSamePathDifferentSeedDifferentPath) {
    // GIVEN two birds from one seed and one from another THEN the first two match exactly
    Bird::Spec spec;
    spec.p0_ned = Vector3f(3, 4, -15);
    spec.seed = 7;
    const Bird a(spec), b(spec);
    spec.seed = 8;
    const Bird c(spec);
    CHECK(a.state(0.0).p_ned.isApprox(Vector3f(3, 4, -15), 1e-5f));
    CHECK(a.state(12.5).p_ned == b.state(12.5).p_ned);
    DOUBLES_EQUAL(a.wingAngle_rad(3.3), b.wingAngle_rad(3.3), 0.0);
    CHECK((a.state(12.5).p_ned - c.state(12.5).p_ned).norm() > 0.1f);
}

TEST(Bird, WandersButKeepsItsMeanCourseAndFacesWhereItFlies) {
    // GIVEN a bird with a 6 m/s mean course north WHEN 30 s have passed THEN it is near 180 m north,
    // facing along its velocity
    Bird::Spec spec;
    spec.v_mean_ned = Vector3f(6, 0, 0);
    spec.wander_m = 5.0f;
    const Bird bird(spec);
    const auto s = bird.state(30.0);
    // Wander is bounded: at most the sum of amplitudes (2 x (1 + 1/2 + 1/3) x 5 m) off the mean.
    CHECK((s.p_ned - Vector3f(180, 0, 0)).norm() < 2.0f * 1.84f * 5.0f * 1.74f);
    const Vector3f nose = s.q_body_to_ned * Vector3f::UnitX();
    CHECK(nose.isApprox(s.v_ned.normalized(), 1e-4f));
    // And the velocity is the derivative of the position
    const Vector3f fd = (bird.state(30.001).p_ned - bird.state(29.999).p_ned) / 0.002f;
    DOUBLES_EQUAL(0.0, (fd - s.v_ned).norm(), 0.05);
}

TEST(Bird, FlapsWithinItsLimits) {
    // GIVEN 20 s of flight THEN the wings beat up past 0.5 rad and down past -0.3 rad, never beyond 0.7
    const Bird bird(Bird::Spec{});
    float lo = 1.0f, hi = -1.0f;
    for (int i = 0; i < 2000; ++i) {
        const float a = bird.wingAngle_rad(i * 0.01);
        lo = std::min(lo, a);
        hi = std::max(hi, a);
    }
    CHECK(hi > 0.5f);
    CHECK(lo < -0.3f);
    CHECK(hi <= 0.71f);
}

TEST(Bird, AddBirdsIsRepeatable) {
    // GIVEN two worlds given the same flock seed THEN their birds fly the same paths
    sim::world::World w1, w2;
    w1.addBirds(42, 5, Vector3f::Zero(), 100.0f);
    w2.addBirds(42, 5, Vector3f::Zero(), 100.0f);
    LONGS_EQUAL(5, w1.birds.size());
    for (size_t i = 0; i < 5; ++i) CHECK(w1.birds[i].state(4.0).p_ned == w2.birds[i].state(4.0).p_ned);
}

TEST_GROUP(World) {};

TEST(World, TheCameraSeesOnlyTheActiveEnemiesAndEveryBird) {
    // GIVEN two enemies, the first gone (past its end or caught), and a flock of three
    sim::world::World w;
    w.enemies.emplace_back(sim::world::SizeClass::kSmall, sim::world::Trajectory::hover(Vector3f(10, 0, -20)));
    w.enemies.emplace_back(sim::world::SizeClass::kLarge, sim::world::Trajectory::hover(Vector3f(30, 5, -20)));
    w.addBirds(7, 3, Vector3f::Zero(), 50.0f);
    // WHEN the world the camera renders is taken, into a reused scratch world
    sim::world::World seen;
    seen.enemies = w.enemies;  // stale content from an earlier frame
    sim::world::activeWorld(w, std::vector<bool>{false, true}, seen);
    // THEN only the active enemy is in it, with every bird
    LONGS_EQUAL(1, seen.enemies.size());
    CHECK(seen.enemies[0].sizeClass() == sim::world::SizeClass::kLarge);
    LONGS_EQUAL(3, seen.birds.size());
}
