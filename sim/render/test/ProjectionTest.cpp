// SPDX-License-Identifier: MIT
#include <cmath>

#include "sim/render/test/RenderTestUtil.hpp"

#include "CppUTest/TestHarness.h"

using Eigen::Vector2f;
using Eigen::Vector3f;
using sim::render::Appearance;
using sim::render::CameraModel;
using sim::render::GroundTruth;
using sim::render::Renderer;
using sim::render::test::horizonY;
using sim::render::test::northPose;
using sim::world::degToRad;

namespace {

Vector2f projectWorld(const CameraModel& cam, const sim::world::CameraPose& pose, const Vector3f& p_ned) {
    return cam.project(pose.r_cam_to_ned.transpose() * (p_ned - pose.p_ned));
}

}  // namespace

TEST_GROUP(Projection) {
    CameraModel cam = CameraModel::piCameraV2();
};

TEST(Projection, PiCameraV2GeometryAt640x480) {
    DOUBLES_EQUAL(320.0 / std::tan(degToRad(31.1f)), cam.fx_px, 1e-3);
    DOUBLES_EQUAL(240.0 / std::tan(degToRad(24.4f)), cam.fy_px, 1e-3);
    DOUBLES_EQUAL(320.0, cam.cx_px, 1e-6);
    DOUBLES_EQUAL(240.0, cam.cy_px, 1e-6);
    const CameraModel hd = CameraModel::piCameraV2(1280, 720);
    DOUBLES_EQUAL(2.0 * cam.fx_px, hd.fx_px, 1e-3);
    DOUBLES_EQUAL(640.0, hd.cx_px, 1e-6);
    // A 16:9 mode is a crop with square pixels, not a squeezed 48.8 degree field
    DOUBLES_EQUAL(hd.fx_px, hd.fy_px, 1e-3);
}

TEST(Projection, PointStraightAheadProjectsToThePrincipalPoint) {
    const auto pose = northPose();
    const Vector2f uv = projectWorld(cam, pose, Vector3f(30, 0, -20));
    DOUBLES_EQUAL(cam.cx_px, uv.x(), 1e-3);
    DOUBLES_EQUAL(cam.cy_px, uv.y(), 1e-3);
}

TEST(Projection, PointToTheBodysRightProjectsRightAndAPointAboveProjectsUp) {
    const auto pose = northPose();
    const Vector2f right = projectWorld(cam, pose, Vector3f(10, 2, -20));  // east of a north-facing body
    DOUBLES_EQUAL(cam.cx_px + cam.fx_px * 0.2, right.x(), 1e-3);
    DOUBLES_EQUAL(cam.cy_px, right.y(), 1e-3);
    const Vector2f above = projectWorld(cam, pose, Vector3f(10, 0, -21));
    DOUBLES_EQUAL(cam.cy_px - cam.fy_px * 0.1, above.y(), 1e-3);
}

TEST(Projection, CameraPitchedUpSeesTheBodyAxisBelowCentre) {
    const auto pose = northPose(0.0f, 0.0f, degToRad(10.0f));
    const Vector2f uv = projectWorld(cam, pose, Vector3f(30, 0, -20));
    DOUBLES_EQUAL(cam.cy_px + cam.fy_px * std::tan(degToRad(10.0f)), uv.y(), 1e-2);
}

TEST(Projection, RayAndProjectAreInverse) {
    const Vector3f r = cam.ray(100.25f, 400.5f);
    const Vector2f uv = cam.project(r * 7.0f);
    DOUBLES_EQUAL(100.25, uv.x(), 1e-3);
    DOUBLES_EQUAL(400.5, uv.y(), 1e-3);
}

TEST_GROUP(Horizon) {
    CameraModel cam = CameraModel::piCameraV2();
    Renderer renderer{cam, Appearance::plain()};
    sim::world::World empty;
    cv::Mat img;
    std::vector<GroundTruth> truth;

    float horizonAt(const sim::world::CameraPose& pose, int col) {
        renderer.render(pose, empty, 0.0, img, truth);
        return horizonY(img, col);
    }
};

TEST(Horizon, LevelFlightPutsTheHorizonOnTheCentreRow) {
    DOUBLES_EQUAL(cam.cy_px, horizonAt(northPose(), 320), 1.0);
    DOUBLES_EQUAL(cam.cy_px, horizonAt(northPose(), 40), 1.0);
}

TEST(Horizon, NoseDownMovesTheHorizonUpAndNoseUpMovesItDown) {
    const float shift = cam.fy_px * std::tan(degToRad(10.0f));
    DOUBLES_EQUAL(cam.cy_px - shift, horizonAt(northPose(0.0f, degToRad(-10.0f)), 320), 1.5);
    DOUBLES_EQUAL(cam.cy_px + shift, horizonAt(northPose(0.0f, degToRad(10.0f)), 320), 1.5);
    // The mount pitch acts the same way as the body pitch
    DOUBLES_EQUAL(cam.cy_px + shift, horizonAt(northPose(0.0f, 0.0f, degToRad(10.0f)), 320), 1.5);
}

TEST(Horizon, RollingRightRaisesTheHorizonOnTheRight) {
    // GIVEN a 10 deg right roll (right wing down)
    const auto pose = northPose(degToRad(10.0f));
    const float left = horizonAt(pose, 20);
    const float right = horizonAt(pose, 620);
    // THEN the horizon is higher (smaller y) on the right, with the roll's slope
    CHECK(right < left);
    const float slope = (left - right) / 600.0f;
    DOUBLES_EQUAL(std::tan(degToRad(10.0f)) * cam.fy_px / cam.fx_px, slope, 0.01);
}
