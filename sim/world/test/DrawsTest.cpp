// SPDX-License-Identifier: MIT
#include <random>

#include "sim/world/Draws.hpp"
#include "sim/world/Frames.hpp"

#include "CppUTest/TestHarness.h"

using Eigen::Vector3f;
using sim::world::Draws;

// The generators' data are only the same under every compiler if each helper takes its draws
// in its documented order; these tests replay that order with single draws from the same seed.
TEST_GROUP(Draws) {};

TEST(Draws, UniformSpansItsRange) {
    std::mt19937 rng(3);
    Draws d(rng);
    float lo = 1e9f, hi = -1e9f;
    for (int i = 0; i < 2000; ++i) {
        const float v = d.uniform(-2.0f, 6.0f);
        lo = v < lo ? v : lo;
        hi = v > hi ? v : hi;
    }
    CHECK(lo >= -2.0f && lo < -1.9f);
    CHECK(hi <= 6.0f && hi > 5.9f);
}

TEST(Draws, AttitudeDrawsYawThenPitchThenRoll) {
    // GIVEN two generators from one seed
    std::mt19937 a(11), b(11);
    Draws da(a), db(b);
    // WHEN one draws an attitude and the other draws yaw, pitch and roll one at a time
    const Eigen::Quaternionf q = da.attitudeDeg(-15, 15, -12, 12, -180, 180);
    const float yaw = db.uniform(-180, 180);
    const float pitch = db.uniform(-12, 12);
    const float roll = db.uniform(-15, 15);
    constexpr float kRadPerDeg = sim::world::kPi / 180.0f;
    // THEN they are the same attitude, and both generators are at the same place
    CHECK(q.isApprox(sim::world::quatFromEuler(roll * kRadPerDeg, pitch * kRadPerDeg, yaw * kRadPerDeg), 1e-6f));
    CHECK_EQUAL(a(), b());
}

TEST(Draws, CentredDrawsZThenYThenX) {
    std::mt19937 a(5), b(5);
    Draws da(a), db(b);
    const Vector3f v = da.centred(Vector3f(0.4f, 0.5f, 0.6f));
    const float z = db.uniform(-0.6f, 0.6f);
    const float y = db.uniform(-0.5f, 0.5f);
    const float x = db.uniform(-0.4f, 0.4f);
    CHECK(v == Vector3f(x, y, z));
    CHECK_EQUAL(a(), b());
}

TEST(Draws, WithinDrawsZThenYThenXEachInItsBounds) {
    std::mt19937 a(8), b(8);
    Draws da(a), db(b);
    const Vector3f lo(0.12f, 0.3f, 0.65f), hi(0.3f, 0.5f, 0.9f);
    const Vector3f v = da.within(lo, hi);
    const float z = db.uniform(0.65f, 0.9f);
    const float y = db.uniform(0.3f, 0.5f);
    const float x = db.uniform(0.12f, 0.3f);
    CHECK(v == Vector3f(x, y, z));
    CHECK_EQUAL(a(), b());
    CHECK((v.array() >= lo.array()).all() && (v.array() <= hi.array()).all());
}
