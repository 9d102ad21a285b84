// SPDX-License-Identifier: MIT
// kestrel --camera sim[:PATH]: the option that picks the simulator's shared frame ring.
#include "firmware/main/Options.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(SimCameraOption){};

TEST(SimCameraOption, SimAloneMeansTheDefaultRingAndSimPathNamesOne) {
    // GIVEN "--camera sim" THEN the sim camera on the default ring (no path)
    const char* plain[] = {"kestrel", "--camera", "sim"};
    fw::Options a;
    CHECK(fw::parseOptions(3, plain, a).ok);
    CHECK(a.camera == fw::CameraKind::kSim);
    CHECK(a.camera_path == nullptr);
    // GIVEN "--camera sim:/dev/shm/x" THEN that ring
    const char* named[] = {"kestrel", "--camera", "sim:/dev/shm/x"};
    fw::Options b;
    CHECK(fw::parseOptions(3, named, b).ok);
    CHECK(b.camera == fw::CameraKind::kSim);
    STRCMP_EQUAL("/dev/shm/x", b.camera_path);
    // GIVEN "--camera sim:" THEN a usage error naming the value
    const char* empty[] = {"kestrel", "--camera", "sim:"};
    fw::Options c;
    const fw::ParseResult r = fw::parseOptions(3, empty, c);
    CHECK_FALSE(r.ok);
    STRCMP_CONTAINS("sim:", r.error);
}
