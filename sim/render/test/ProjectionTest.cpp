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
    // GIVEN the Pi Camera V2 at 640 x 480 THEN fx, fy come from the half fields 31.1 and 24.4 deg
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
    // GIVEN a level north-facing camera and a point due north at its height THEN it projects to (cx, cy)
    const auto pose = northPose();
    const Vector2f uv = projectWorld(cam, pose, Vector3f(30, 0, -20));
    DOUBLES_EQUAL(cam.cx_px, uv.x(), 1e-3);
    DOUBLES_EQUAL(cam.cy_px, uv.y(), 1e-3);
}

TEST(Projection, PointToTheBodysRightProjectsRightAndAPointAboveProjectsUp) {
    // GIVEN points 10 m ahead, 2 m right / 1 m up THEN they land fx * 0.2 right / fy * 0.1 up of centre
    const auto pose = northPose();
    const Vector2f right = projectWorld(cam, pose, Vector3f(10, 2, -20));  // east of a north-facing body
    DOUBLES_EQUAL(cam.cx_px + cam.fx_px * 0.2, right.x(), 1e-3);
    DOUBLES_EQUAL(cam.cy_px, right.y(), 1e-3);
    const Vector2f above = projectWorld(cam, pose, Vector3f(10, 0, -21));
    DOUBLES_EQUAL(cam.cy_px - cam.fy_px * 0.1, above.y(), 1e-3);
}

TEST(Projection, CameraPitchedUpSeesTheBodyAxisBelowCentre) {
    // GIVEN a camera mounted 10 deg up THEN a point on the body's axis is fy * tan(10 deg) below centre
    const auto pose = northPose(0.0f, 0.0f, degToRad(10.0f));
    const Vector2f uv = projectWorld(cam, pose, Vector3f(30, 0, -20));
    DOUBLES_EQUAL(cam.cy_px + cam.fy_px * std::tan(degToRad(10.0f)), uv.y(), 1e-2);
}

TEST(Projection, RayAndProjectAreInverse) {
    // GIVEN an image point THEN projecting any point on its ray returns it
    const Vector3f r = cam.ray(100.25f, 400.5f);
    const Vector2f uv = cam.project(r * 7.0f);
    DOUBLES_EQUAL(100.25, uv.x(), 1e-3);
    DOUBLES_EQUAL(400.5, uv.y(), 1e-3);
}

TEST(Projection, PointAtPlacesAnObjectAtAPixelAndRange) {
    // GIVEN a tilted, rolled camera somewhere
    const auto pose = sim::world::cameraPoseFromVehicle(Vector3f(5, -3, -12), sim::world::quatFromEuler(0.2f, -0.1f, 2.0f),
                                                        degToRad(8.0f));
    // WHEN a point is placed at pixel (100, 400), 17 m away
    const Vector3f p = cam.pointAt(pose, 100.0f, 400.0f, 17.0f);
    // THEN it is 17 m away and projects back to that pixel
    DOUBLES_EQUAL(17.0, (p - pose.p_ned).norm(), 1e-4);
    const Vector2f uv = cam.projectWorld(pose, p);
    DOUBLES_EQUAL(100.0, uv.x(), 1e-2);
    DOUBLES_EQUAL(400.0, uv.y(), 1e-2);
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
    // GIVEN level flight at zero mount pitch THEN the horizon crosses every column at cy (+-1 px)
    DOUBLES_EQUAL(cam.cy_px, horizonAt(northPose(), 320), 1.0);
    DOUBLES_EQUAL(cam.cy_px, horizonAt(northPose(), 40), 1.0);
}

TEST(Horizon, NoseDownMovesTheHorizonUpAndNoseUpMovesItDown) {
    // GIVEN the body pitched 10 deg down, then up, then the mount pitched up THEN the horizon moves
    // by fy * tan(10 deg), up for nose-down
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
