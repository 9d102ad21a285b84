// SPDX-License-Identifier: MIT
#include <cmath>

#include "guidance/Frames.hpp"

// CppUTest last: its operator new macros must not reach the placement new in Eigen.
#include "CppUTest/TestHarness.h"

using namespace guidance;

namespace {
void checkVec(const Vec3f& expected, const Vec3f& actual) {
    DOUBLES_EQUAL(expected.x(), actual.x(), 1e-5);
    DOUBLES_EQUAL(expected.y(), actual.y(), 1e-5);
    DOUBLES_EQUAL(expected.z(), actual.z(), 1e-5);
}
}  // namespace

TEST_GROUP(Frames){};

TEST(Frames, BodyToNedByHeadingMatchesPx4BodyNed) {
    // GIVEN heading east: forward is east, right is south
    const Mat3f r = rotationBodyToNedByHeading(degToRad(90.0f));
    checkVec(Vec3f(0.0f, 1.0f, 0.0f), r * Vec3f::UnitX());
    checkVec(Vec3f(-1.0f, 0.0f, 0.0f), r * Vec3f::UnitY());
    checkVec(Vec3f::UnitZ(), r * Vec3f::UnitZ());
    // AND with no tilt the full attitude gives the same matrix
    CHECK((rotationBodyToNed(0.0f, 0.0f, degToRad(90.0f)) - r).norm() < 1e-5f);
}

TEST(Frames, CameraAxesMapToBodyAndTiltPointsUp) {
    // GIVEN an untilted camera: optical z is body forward, x right, y down
    const Mat3f r0 = rotationCameraToBody(0.0f);
    checkVec(Vec3f::UnitX(), r0 * Vec3f::UnitZ());
    checkVec(Vec3f::UnitY(), r0 * Vec3f::UnitX());
    checkVec(Vec3f::UnitZ(), r0 * Vec3f::UnitY());
    // WHEN tilted up by 30 degrees THEN the optical axis points up (negative body z)
    const Vec3f axis = rotationCameraToBody(degToRad(30.0f)) * Vec3f::UnitZ();
    DOUBLES_EQUAL(std::cos(degToRad(30.0f)), axis.x(), 1e-5);
    DOUBLES_EQUAL(-std::sin(degToRad(30.0f)), axis.z(), 1e-5);
}

TEST(Frames, HeadingAndAzimuth) {
    const Quatf q(rotationBodyToNed(0.2f, -0.1f, degToRad(-120.0f)));
    DOUBLES_EQUAL(degToRad(-120.0f), headingOf(q), 1e-4);
    DOUBLES_EQUAL(degToRad(135.0f), azimuthOf(Vec3f(-1.0f, 1.0f, 5.0f)), 1e-5);
    DOUBLES_EQUAL(0.0, azimuthOf(Vec3f(0.0f, 0.0f, 3.0f)), 1e-6);
}
