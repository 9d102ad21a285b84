// SPDX-License-Identifier: MIT
#include <cmath>

#include "sim/vehicle/Multirotor.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

TEST_GROUP(Multirotor) {
    sim::Multirotor body;
    void fly(double seconds, const Eigen::Vector3d& v, double yaw = 0.0) {
        for (int i = 0; i < static_cast<int>(seconds * 400); ++i) body.step(1.0 / 400, v, yaw);
    }
};

TEST(Multirotor, FirstOrderResponseNearTau) {
    // GIVEN a hovering vehicle, WHEN 2 m/s north is commanded (below every limit)
    body.reset(Eigen::Vector3d(0, 0, -10), 0.0);
    fly(0.3, Eigen::Vector3d(2, 0, 0));
    // THEN after one time constant it reached about 63 % of the step
    DOUBLES_EQUAL(2.0 * (1.0 - std::exp(-1.0)), body.velocityNed().x(), 0.08);
    fly(3.0, Eigen::Vector3d(2, 0, 0));
    DOUBLES_EQUAL(2.0, body.velocityNed().x(), 0.01);
}

TEST(Multirotor, AccelerationAndSpeedLimits) {
    body.reset(Eigen::Vector3d(0, 0, -10), 0.0);
    double max_a = 0;
    for (int i = 0; i < 4000; ++i) {
        body.step(1.0 / 400, Eigen::Vector3d(30, 0, 0), 0.0);
        max_a = std::max(max_a, std::hypot(body.accelNed().x(), body.accelNed().y()));
    }
    CHECK(max_a <= 5.0 + 1e-9);
    DOUBLES_EQUAL(12.0, body.velocityNed().x(), 1e-6);
}

TEST(Multirotor, PitchesNoseDownToAccelerateForward) {
    body.reset(Eigen::Vector3d(0, 0, -10), 0.0);
    body.step(1.0 / 400, Eigen::Vector3d(10, 0, 0), 0.0);
    const Eigen::Matrix3d r = body.attitude().toRotationMatrix();
    const double pitch = -std::asin(r(2, 0));
    CHECK(pitch < -0.3);  // about atan(5 / 9.81) nose down
}

TEST(Multirotor, StaysOnGroundUntilClimbCommanded) {
    body.reset(Eigen::Vector3d(0, 0, 0), 0.0);
    fly(1.0, Eigen::Vector3d(3, 0, 0.5));
    CHECK_TRUE(body.onGround());
    fly(2.0, Eigen::Vector3d(0, 0, -1));
    CHECK_FALSE(body.onGround());
    CHECK(body.positionNed().z() < -1.0);
}

TEST(Multirotor, YawRateLimited) {
    body.reset(Eigen::Vector3d(0, 0, -5), 0.0);
    fly(0.5, Eigen::Vector3d::Zero(), 3.0);
    DOUBLES_EQUAL(1.57 * 0.5, body.yaw(), 0.01);
}

TEST(Multirotor, GustsAreDeterministicPerSeed) {
    sim::MultirotorParams p;
    p.gust_sigma_mps = 2.0;
    sim::Multirotor a(p, 7), b(p, 7), c(p, 8);
    for (sim::Multirotor* m : {&a, &b, &c}) {
        m->reset(Eigen::Vector3d(0, 0, -10), 0);
        for (int i = 0; i < 800; ++i) m->step(1.0 / 400, Eigen::Vector3d::Zero(), 0);
    }
    CHECK(a.positionNed() == b.positionNed());
    CHECK(a.positionNed() != c.positionNed());
}
