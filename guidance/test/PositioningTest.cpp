// SPDX-License-Identifier: MIT
#include <cmath>

#include "guidance/TargetPositioning.hpp"
#include "guidance/test/SyntheticScene.hpp"

// CppUTest last: its operator new macros must not reach the placement new in Eigen.
#include "CppUTest/TestHarness.h"

using namespace guidance;

TEST_GROUP(Positioning){};

TEST(Positioning, StadiametricRangeWithinOnePercentFrom2To20m) {
    // GIVEN noise-free pinhole boxes of each class at 2..20 m and bearings across the frame
    const CameraModel cam(CameraParams{});
    const PositioningParams pp = test::squareTable();
    float worst = 0.0f;
    int cases = 0;
    for (uint8_t cls = 0; cls < kClassCount; ++cls) {
        const ClassSize& s = pp.class_size[cls];
        for (float z = 2.0f; z <= 20.0f; z += 1.0f) {
            for (float fx = -0.7f; fx <= 0.71f; fx += 0.35f) {
                for (float fy = -0.6f; fy <= 0.61f; fy += 0.6f) {
                    const Vec3f p(fx * z * std::tan(degToRad(31.1f)),
                                  fy * z * std::tan(degToRad(24.4f)), z);
                    const BoxDetection b = test::renderBox(cam, p, s.width_m, s.height_m, cls);
                    // WHEN the corrected positioning ranges them
                    const CameraMeasurement m = positionCorrected(b, cam, pp);
                    if (m.clipped) continue;  // a 0.6 m target at 2 m off-axis leaves the frame
                    CHECK(m.range_valid);
                    const float err = std::fabs(m.range_m - p.norm()) / p.norm();
                    worst = err > worst ? err : worst;
                    DOUBLES_EQUAL(std::atan(p.x() / p.z()), m.azimuth_rad, 1e-3);
                    ++cases;
                }
            }
        }
    }
    // THEN every range is within 1 % of the truth
    CHECK(cases > 500);
    CHECK(worst <= 0.01f);
}

TEST(Positioning, RadialDistortionIsUndoneBeforeRanging) {
    // GIVEN a calibrated lens with barrel distortion and a target off-axis at 8 m
    CameraParams cp;
    cp.k1 = -0.12f;
    cp.k2 = 0.02f;
    const CameraModel cam(cp);
    const Vec3f p(2.5f, -1.5f, 8.0f);
    const BoxDetection b = test::renderBox(cam, p, 0.35f, 0.35f);
    // WHEN ranged with the calibration and without it
    const CameraMeasurement with = positionCorrected(b, cam, test::squareTable());
    const CameraMeasurement without =
        positionCorrected(b, CameraModel(CameraParams{}), test::squareTable());
    // THEN the calibrated range is within 1 % and the uncalibrated one is worse
    const float err_with = std::fabs(with.range_m - p.norm()) / p.norm();
    const float err_without = std::fabs(without.range_m - p.norm()) / p.norm();
    CHECK(err_with < 0.01f);
    CHECK(err_without > 2.0f * err_with);
    CHECK((with.p_cam_m - p).norm() < 0.1f);
}

TEST(Positioning, ClippedBoxIsFlaggedAndGivesBearingOnly) {
    // GIVEN a target whose box runs off the left edge of the frame
    const CameraModel cam(CameraParams{});
    BoxDetection b = test::renderBox(cam, Vec3f(-2.0f, 0.0f, 3.0f), 0.6f, 0.6f, 2);
    b.x_min = 0.0f;
    // WHEN positioned
    const CameraMeasurement m = positionCorrected(b, cam, test::squareTable());
    // THEN it is flagged, not ranged, and its ray still points left
    CHECK(m.valid);
    CHECK(m.clipped);
    CHECK_FALSE(m.range_valid);
    DOUBLES_EQUAL(1.0, m.p_cam_m.norm(), 1e-5);
    CHECK(m.p_cam_m.x() < 0.0f);
}

TEST(Positioning, UncertaintyGrowsWithRange) {
    const CameraModel cam(CameraParams{});
    const PositioningParams pp = test::squareTable();
    float prev = 0.0f;
    for (float z = 2.0f; z <= 20.0f; z += 3.0f) {
        const CameraMeasurement m =
            positionCorrected(test::renderBox(cam, Vec3f(0.0f, 0.0f, z), 0.35f, 0.35f), cam, pp);
        CHECK(m.sigma_range_m > prev);
        // the covariance (frame-to-frame noise) is part of the total range uncertainty
        CHECK(m.cov_cam_m2(2, 2) > 0.0f);
        CHECK(m.cov_cam_m2(2, 2) < m.sigma_range_m * m.sigma_range_m);
        prev = m.sigma_range_m;
    }
    CHECK(prev > 1.0f);  // 20 m: class spread and ~10 px boxes make it metres
}

TEST(Positioning, LowConfidenceOrUnknownClassGivesNothing) {
    const CameraModel cam(CameraParams{});
    BoxDetection b = test::renderBox(cam, Vec3f(0.0f, 0.0f, 5.0f), 0.35f, 0.35f);
    b.confidence = 0.7f;  // the paper's test is "more than" the threshold
    CHECK_FALSE(positionCorrected(b, cam, test::squareTable()).valid);
    CHECK_FALSE(positionPaper(b, CameraParams{}, PositioningParams{}).valid);
    b.confidence = 0.9f;
    b.class_id = 7;
    CHECK_FALSE(positionCorrected(b, cam, test::squareTable()).valid);
}

TEST(Positioning, OnlyABoxOverConfConfirmMayConfirmATrack) {
    const CameraModel cam(CameraParams{});
    PositioningParams pp = test::squareTable();
    pp.confidence_min = 0.7f;
    pp.confidence_confirm = 0.75f;
    BoxDetection b = test::renderBox(cam, Vec3f(0.0f, 0.0f, 5.0f), 0.35f, 0.35f);
    // GIVEN a box between the two thresholds: it updates a track but starts none
    b.confidence = 0.72f;
    CameraMeasurement m = positionCorrected(b, cam, pp);
    CHECK_TRUE(m.valid);
    CHECK_FALSE(m.confirms);
    // AND one at conf_confirm itself is still under it ("more than", as conf_min)
    b.confidence = 0.75f;
    CHECK_FALSE(positionCorrected(b, cam, pp).confirms);
    b.confidence = 0.76f;
    m = positionCorrected(b, cam, pp);
    CHECK_TRUE(m.valid);
    CHECK_TRUE(m.confirms);
    // AND the paper's one threshold confirms whatever it keeps
    b.confidence = 0.72f;
    m = positionPaper(b, CameraParams{}, pp);
    CHECK_TRUE(m.valid);
    CHECK_TRUE(m.confirms);
}

TEST(Positioning, PaperFollowsAlgorithm1) {
    // GIVEN a 10 % box centred at (0.75, 0.25) of the frame
    const float side = std::sqrt(0.1f);
    BoxDetection b{0,
                   0.9f,
                   0.75f - side / 2.0f,
                   0.25f - side / 2.0f,
                   0.75f + side / 2.0f,
                   0.25f + side / 2.0f};
    const CameraMeasurement m = positionPaper(b, CameraParams{}, PositioningParams{});
    // THEN centre_modified is (0.5, 0.5), z_D = -3.42 * 0.1 + 2.2, and the lateral laws apply
    DOUBLES_EQUAL(0.5, m.centre_x, 1e-5);
    DOUBLES_EQUAL(0.5, m.centre_y, 1e-5);
    DOUBLES_EQUAL(0.1, m.size, 1e-5);
    const float z = -3.42f * 0.1f + 2.2f;
    const PaperXyz d = paperXyzOf(m);
    DOUBLES_EQUAL(z, d.z_d, 1e-5);
    DOUBLES_EQUAL(std::tan(0.5f * 31.1f * kPi / 180.0f) * z, d.x_d, 1e-5);
    DOUBLES_EQUAL(std::tan(0.5f * 24.4f * kPi / 180.0f) * z, d.y_d, 1e-5);
    // AND no position at all for size >= 0.5
    BoxDetection big{0, 0.9f, 0.1f, 0.1f, 0.9f, 0.9f};
    CHECK_FALSE(positionPaper(big, CameraParams{}, PositioningParams{}).valid);
}
