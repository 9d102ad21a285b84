// SPDX-License-Identifier: MIT
#include <cmath>
#include <random>

#include "sim/render/CameraModel.hpp"
#include "sim/scenario/DatasetDump.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

namespace {
constexpr float kDeg = 3.14159265f / 180.0f;
}

TEST_GROUP(EncounterLook){};

TEST(EncounterLook, PutsTheDroneAheadNearTheCamerasHeightAtTheRangeAsked) {
    // GIVEN 500 draws at ranges over the sweep's 10-40 m
    std::mt19937 rng(3);
    const auto cam = sim::render::CameraModel::piCameraV2(640, 480);
    int in_view = 0;
    for (int i = 0; i < 500; ++i) {
        const float range_m = 10.0f + 0.06f * static_cast<float>(i);
        sim::world::CameraPose pose;
        const Eigen::Vector3f at = sim::scenario::encounterLook(rng, range_m, pose);
        const Eigen::Vector3f los = at - pose.p_ned;
        // THEN the drone is range_m away, within 5 deg of the camera's height
        DOUBLES_EQUAL(range_m, los.norm(), 1e-3 * range_m);
        CHECK(std::fabs(std::asin(-los.z() / los.norm())) <= 5.0f * kDeg + 1e-4f);
        // AND within 25 deg of where the level camera looks (its roll and pitch move that little)
        const Eigen::Vector3f axis = pose.r_cam_to_ned.col(2);
        const float off = std::fabs(std::remainder(std::atan2(los.y(), los.x()) - std::atan2(axis.y(), axis.x()),
                                                   2.0f * 3.14159265f));
        CHECK(off <= 26.0f * kDeg);
        // AND the camera flies 10-40 m up, in cruise: its optical axis within 10 deg of level
        CHECK(-pose.p_ned.z() >= 10.0f && -pose.p_ned.z() <= 40.0f);
        CHECK(std::fabs(std::asin(axis.z())) <= 10.0f * kDeg);
        const Eigen::Vector2f px = cam.projectWorld(pose, at);
        if ((pose.r_cam_to_ned.transpose() * los).z() > 0.0f && px.x() >= 0.0f && px.y() >= 0.0f &&
            px.x() < static_cast<float>(cam.width_px) && px.y() < static_cast<float>(cam.height_px))
            ++in_view;
    }
    // AND nearly every draw is in the picture (the sweep retries the rest)
    CHECK(in_view >= 450);
}
