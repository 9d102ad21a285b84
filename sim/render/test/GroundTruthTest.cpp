// SPDX-License-Identifier: MIT
#include <cmath>

#include "sim/render/YoloLabel.hpp"
#include "sim/render/test/RenderTestUtil.hpp"

#include "CppUTest/TestHarness.h"

using Eigen::Vector3f;
using sim::render::Appearance;
using sim::render::CameraModel;
using sim::render::GroundTruth;
using sim::render::Renderer;
using sim::render::test::imageHash;
using sim::render::test::northPose;
using sim::render::test::oneEnemy;
using sim::world::SizeClass;

TEST_GROUP(GroundTruth) {
    CameraModel cam = CameraModel::piCameraV2();
    Renderer renderer{cam, Appearance::plain()};
    cv::Mat img;
    std::vector<GroundTruth> truth;

    GroundTruth renderOne(const Vector3f& p_ned, SizeClass size = SizeClass::kMedium) {
        renderer.render(northPose(), oneEnemy(p_ned, size), 0.0, img, truth);
        LONGS_EQUAL(1, truth.size());
        return truth[0];
    }
};

TEST(GroundTruth, QuadAt10mHasTheSpanTimesFocalOverRangeWidth) {
    // GIVEN a 0.35 m quad 10 m straight ahead, level and nose-on
    const GroundTruth g = renderOne(Vector3f(10, 0, -20));
    // THEN its box is 0.35 * fx / 10 px wide (within 10 %), centred, unclipped and visible
    const double expected = 0.35 * cam.fx_px / 10.0;
    DOUBLES_EQUAL(expected, g.w_px, 0.1 * expected);
    DOUBLES_EQUAL(cam.cx_px, g.x_px + 0.5 * g.w_px, 0.5);
    CHECK(g.visible);
    CHECK(g.in_front);
    CHECK_FALSE(g.clipped);
    CHECK(g.kind == GroundTruth::Kind::kEnemy);
    CHECK(g.size_class == SizeClass::kMedium);
    DOUBLES_EQUAL(10.0, g.range_m, 1e-4);
}

TEST(GroundTruth, BoxShrinksAsOneOverRange) {
    // GIVEN the same quad at 5, 10, 20 and 40 m THEN width x range stays the same (within 3 %)
    const float w5 = renderOne(Vector3f(5, 0, -20)).w_px;
    const float w10 = renderOne(Vector3f(10, 0, -20)).w_px;
    const float w20 = renderOne(Vector3f(20, 0, -20)).w_px;
    const float w40 = renderOne(Vector3f(40, 0, -20)).w_px;
    DOUBLES_EQUAL(1.0, (w10 * 10.0f) / (w5 * 5.0f), 0.03);
    DOUBLES_EQUAL(1.0, (w20 * 20.0f) / (w10 * 10.0f), 0.03);
    DOUBLES_EQUAL(1.0, (w40 * 40.0f) / (w10 * 10.0f), 0.03);
}

TEST(GroundTruth, SizeClassesScaleTheBox) {
    // GIVEN a small and a large quad at 10 m THEN their widths are in the ratio of their spans
    const float small = renderOne(Vector3f(10, 0, -20), SizeClass::kSmall).w_px;
    const float large = renderOne(Vector3f(10, 0, -20), SizeClass::kLarge).w_px;
    DOUBLES_EQUAL(0.6 / 0.25, large / small, 0.1);
}

TEST(GroundTruth, RangeAndBearingOfAnOffsetEnemy) {
    // GIVEN an enemy 10 m ahead, 2 m right and 1 m above
    const GroundTruth g = renderOne(Vector3f(10, 2, -21));
    DOUBLES_EQUAL(std::sqrt(105.0), g.range_m, 1e-4);
    DOUBLES_EQUAL(std::atan2(2.0, 10.0), g.azimuth_rad, 1e-5);
    DOUBLES_EQUAL(std::atan2(1.0, std::sqrt(104.0)), g.elevation_rad, 1e-5);
    // AND its box sits right of and above the centre
    CHECK(g.x_px > cam.cx_px);
    CHECK(g.y_px + g.h_px < cam.cy_px);
}

TEST(GroundTruth, EnemyAtTheFrameEdgeIsClippedButVisible) {
    // GIVEN an enemy whose centre is on the right edge of the field of view
    const float edge_east = 10.0f * std::tan(31.1f * 3.14159265f / 180.0f);
    const GroundTruth g = renderOne(Vector3f(10, edge_east, -20));
    // THEN the box is cut at the right edge, flagged clipped, and still visible
    CHECK(g.clipped);
    CHECK(g.visible);
    DOUBLES_EQUAL(cam.width_px, g.x_px + g.w_px, 1e-3);
    CHECK(g.w_px < 0.35f * cam.fx_px / 10.0f * 0.7f);
    // AND the enemy is drawn: the last column differs from an empty frame's
    const cv::Mat with = img.clone();
    renderer.render(northPose(), sim::world::World{}, 0.0, img, truth);
    CHECK(cv::norm(with.colRange(630, 640), img.colRange(630, 640), cv::NORM_L1) > 100.0);
}

TEST(GroundTruth, EnemyOutsideTheFieldOfViewIsNotVisible) {
    // GIVEN an enemy 50 deg to the right (the half field is 31 deg) THEN it is in front but not visible
    const GroundTruth g = renderOne(Vector3f(10, 12, -20));  // 50 deg right
    CHECK(g.in_front);
    CHECK_FALSE(g.visible);
}

TEST(GroundTruth, EnemyBehindTheCameraIsNotVisibleAndDrawsNothing) {
    // GIVEN an enemy 5 m behind the camera
    const GroundTruth g = renderOne(Vector3f(-5, 0, -20));
    const uint64_t with = imageHash(img);
    // THEN it is reported neither in front nor visible, and the frame equals an empty one
    CHECK_FALSE(g.in_front);
    CHECK_FALSE(g.visible);
    DOUBLES_EQUAL(5.0, g.range_m, 1e-4);
    renderer.render(northPose(), sim::world::World{}, 0.0, img, truth);
    CHECK_EQUAL(imageHash(img), with);
}

TEST(GroundTruth, EnemyStraddlingTheNearPlaneIsClipped) {
    // GIVEN a large quad whose centre is 0.1 m ahead of the camera (parts are behind it)
    const GroundTruth g = renderOne(Vector3f(0.1f, 0, -20), SizeClass::kLarge);
    CHECK(g.in_front);
    CHECK(g.clipped);
    CHECK(g.visible);
    // THEN its clipped box covers the whole width of the frame
    DOUBLES_EQUAL(0.0, g.x_px, 1e-3);
    DOUBLES_EQUAL(cam.width_px, g.w_px, 1e-3);
}

TEST(GroundTruth, EnemyIsPaintedInsideItsBox) {
    // GIVEN a quad at 8 m WHEN the frame is compared with an empty one THEN the changed pixels
    // fill the reported box
    const GroundTruth g = renderOne(Vector3f(8, 0, -20));
    const cv::Mat with = img.clone();
    renderer.render(northPose(), sim::world::World{}, 0.0, img, truth);
    cv::Mat diff;
    cv::absdiff(with, img, diff);
    cv::Mat grey;
    cv::cvtColor(diff, grey, cv::COLOR_BGR2GRAY);
    const cv::Rect changed = cv::boundingRect(grey > 20);
    // The changed pixels fill the box to within a pixel on each side
    DOUBLES_EQUAL(g.x_px, changed.x, 1.5);
    DOUBLES_EQUAL(g.x_px + g.w_px, changed.x + changed.width, 1.5);
    DOUBLES_EQUAL(g.y_px, changed.y, 1.5);
    DOUBLES_EQUAL(g.y_px + g.h_px, changed.y + changed.height, 1.5);
}

TEST(GroundTruth, BirdsAreReportedAfterEnemiesWithTheirOwnKind) {
    // GIVEN an enemy at 30 m and a bird nearer, to the left THEN the truth lists the enemy first,
    // then the bird, visible and left of centre
    sim::world::World w = oneEnemy(Vector3f(30, 0, -20));
    sim::world::Bird::Spec spec;
    spec.p0_ned = Vector3f(15, -1, -21);
    spec.wander_m = 0.0f;
    w.birds.emplace_back(spec);
    renderer.render(northPose(), w, 0.0, img, truth);
    LONGS_EQUAL(2, truth.size());
    CHECK(truth[0].kind == GroundTruth::Kind::kEnemy);
    CHECK(truth[1].kind == GroundTruth::Kind::kBird);
    CHECK(truth[1].visible);
    CHECK(truth[1].x_px + truth[1].w_px < cam.cx_px);
}

TEST(GroundTruth, YoloLineIsNormalisedCentreAndSizeAndOnlyForVisibleObjects) {
    // GIVEN a 32 x 24 px box at (64, 48) in a 640 x 480 frame THEN its line is centre and size over
    // the frame size, birds too under the class given; an invisible object gets none
    GroundTruth g;
    g.visible = true;
    g.x_px = 64.0f;
    g.y_px = 48.0f;
    g.w_px = 32.0f;
    g.h_px = 24.0f;
    STRCMP_EQUAL("0 0.125000 0.125000 0.050000 0.050000", sim::render::yoloLine(g, cam, 0).c_str());
    g.kind = GroundTruth::Kind::kBird;
    STRCMP_EQUAL("1 0.125000 0.125000 0.050000 0.050000", sim::render::yoloLine(g, cam, 1).c_str());
    g.kind = GroundTruth::Kind::kEnemy;
    g.visible = false;
    STRCMP_EQUAL("", sim::render::yoloLine(g, cam, 0).c_str());
}
