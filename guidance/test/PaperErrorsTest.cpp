// SPDX-License-Identifier: MIT
// Each error in the paper's text (docs/architecture.md, "The paper, and where we correct it")
// shown on the `paper` profile, and its fix shown on `corrected`.
#include <cmath>

#include "guidance/GuidanceLaw.hpp"
#include "guidance/TargetPositioning.hpp"
#include "guidance/test/SyntheticScene.hpp"

// CppUTest last: its operator new macros must not reach the placement new in Eigen.
#include "CppUTest/TestHarness.h"

using namespace guidance;

namespace {
CameraMeasurement centredBox(float size) {
    // A square-ish centred box of the given area fraction, through Algorithm 1.
    const float side = std::sqrt(size);
    BoxDetection b{
        1, 0.9f, 0.5f - side / 2.0f, 0.5f - side / 2.0f, 0.5f + side / 2.0f, 0.5f + side / 2.0f};
    return positionPaper(b, CameraParams{}, PositioningParams{});
}
}  // namespace

TEST_GROUP(PaperErrors){};

TEST(PaperErrors, DepthLawJumpsAt004And04) {
    // GIVEN the printed three-piece depth law
    // WHEN it is evaluated either side of its break points
    const float below_004 = paperDepthLaw(0.04f);
    const float above_004 = paperDepthLaw(0.0401f);
    const float below_04 = paperDepthLaw(0.4f);
    const float above_04 = paperDepthLaw(0.4001f);
    // THEN it jumps by about 0.34 m at 0.04 and by about 1.6 m at 0.4 (a continuous range law
    // changes by millimetres over a 1e-4 step in size)
    DOUBLES_EQUAL(2.4, below_004, 1e-4);
    CHECK(below_004 - above_004 > 0.3f);
    DOUBLES_EQUAL(0.832, below_04, 1e-3);
    CHECK(below_04 - above_04 > 1.6f);
}

TEST(PaperErrors, DepthLawIsNegativeAbove04) {
    // GIVEN a box covering 45 % of the frame (inside the paper's "size < 0.5" branch)
    const CameraMeasurement m = centredBox(0.45f);
    // THEN Algorithm 1 puts the target behind the camera: z_D = -3.25 * 0.45 + 0.5 < 0
    CHECK(m.valid);
    CHECK(m.p_cam_m.z() < 0.0f);
    DOUBLES_EQUAL(-0.9625, m.p_cam_m.z(), 1e-3);
}

TEST(PaperErrors, CorrectedRangeIsContinuousAndPositiveAcrossTheBreakPoints) {
    // GIVEN the corrected stadiametric law on the same centred boxes
    const CameraModel cam(CameraParams{});
    const PositioningParams pp = test::squareTable();
    const float sizes[] = {0.0399f, 0.0401f, 0.3999f, 0.4001f, 0.45f};
    float ranges[5];
    for (int i = 0; i < 5; ++i) {
        const float side = std::sqrt(sizes[i]);
        BoxDetection b{1,
                       0.9f,
                       0.5f - side / 2.0f,
                       0.5f - side / 2.0f,
                       0.5f + side / 2.0f,
                       0.5f + side / 2.0f};
        const CameraMeasurement m = positionCorrected(b, cam, pp);
        CHECK(m.range_valid);
        ranges[i] = m.range_m;
        CHECK(ranges[i] > 0.0f);
    }
    // THEN range ~ 1/sqrt(area): no jump at 0.04 or 0.4, and a 45 % box is close, not behind
    DOUBLES_EQUAL(ranges[0] * std::sqrt(sizes[0] / sizes[1]), ranges[1], 1e-3 * ranges[0]);
    DOUBLES_EQUAL(ranges[2] * std::sqrt(sizes[2] / sizes[3]), ranges[3], 1e-3 * ranges[2]);
    CHECK(ranges[4] < ranges[3]);
}

TEST(PaperErrors, TanOfScaledAngleIsNotThePinholeBearing) {
    // GIVEN a target 1.5 m right of the axis at 5 m depth, rendered through the pinhole model
    const CameraParams cp;
    const CameraModel cam(cp);
    const BoxDetection b = test::renderBox(cam, Vec3f(1.5f, 0.0f, 5.0f), 0.35f, 0.35f);
    const CameraMeasurement m = positionCorrected(b, cam, test::squareTable());
    const float c = m.centre_x;
    // WHEN Algorithm 1's lateral law is given the true depth
    const float x_paper = std::tan(c * degToRad(31.1f)) * 5.0f;
    const float x_pinhole = c * std::tan(degToRad(31.1f)) * 5.0f;
    // THEN tan(c * 31.1 deg) is about 8 % short while c * tan(31.1 deg) (bearing
    // atan(c * tan 31.1 deg)) is exact; at the frame edge (c = 1) the two agree, the error is
    // largest between centre and edge
    DOUBLES_EQUAL(1.5, x_pinhole, 1e-3);
    CHECK(std::fabs(x_paper - 1.5f) > 0.1f);
    DOUBLES_EQUAL(std::tan(degToRad(31.1f)), std::tan(1.0f * degToRad(31.1f)), 1e-6);
    DOUBLES_EQUAL(std::atan(c * std::tan(degToRad(31.1f))), m.azimuth_rad, 1e-4);
    float worst = 0.0f;
    for (float cc = 0.0f; cc <= 1.0f; cc += 0.01f) {
        const float err = cc * std::tan(degToRad(31.1f)) - std::tan(cc * degToRad(31.1f));
        worst = err > worst ? err : worst;
    }
    CHECK(worst > 0.02f);  // up to 0.024 z lateral error: 0.5 m at 20 m
}

TEST(PaperErrors, Algorithm2MixesAxesAtHeading90) {
    // GIVEN a threat 10 m ahead and 2 m to the LEFT, the vehicle heading east (90 deg)
    CameraMeasurement m;
    m.valid = m.range_valid = true;
    m.p_cam_m = Vec3f(-2.0f, 0.0f, 10.0f);
    const LawParams lp;
    // WHEN the paper's no-net law runs
    const LawOutput paper = paperLaw(m, 90.0f, false, lp);
    // THEN its north velocity is k1 * depth (north is the vehicle's left: toward the threat),
    // and the lateral offset x_D has no effect at all (e = -k1 cos 90 x_D = 0)
    DOUBLES_EQUAL(lp.k1 * 10.0f, paper.sp.v_ned_mps.x(), 1e-4);
    DOUBLES_EQUAL(0.0, paper.sp.v_ned_mps.y(), 1e-4);
    // AND the body->NED rotation by heading of the same body command (0 fwd, -k1 y_b right)
    const Vec3f body(0.0f, -lp.k1 * -2.0f, 0.0f);
    const Vec3f ned = rotationBodyToNedByHeading(degToRad(90.0f)) * body;
    // points south, the vehicle's right: away from the threat
    DOUBLES_EQUAL(-lp.k1 * 2.0f, ned.x(), 1e-4);
    DOUBLES_EQUAL(0.0, ned.y(), 1e-4);
    CHECK(ned.x() * paper.sp.v_ned_mps.x() < 0.0f);  // opposite directions
    // AND at heading 0 the two agree on the lateral axis (the paper's case in jMAVSim)
    const LawOutput paper0 = paperLaw(m, 0.0f, false, lp);
    const Vec3f ned0 = rotationBodyToNedByHeading(0.0f) * body;
    DOUBLES_EQUAL(ned0.y(), paper0.sp.v_ned_mps.y(), 1e-4);
}

TEST(PaperErrors, CorrectedAvoidanceStepsAwayAtHeading90) {
    // GIVEN the same geometry in NED: vehicle heading east, threat 10 m east and 2 m north
    TargetState t;
    t.valid = true;
    t.r_ned_m = Vec3f(2.0f, 10.0f, 0.0f);
    t.v_rel_ned_mps = Vec3f(0.0f, -6.0f, 0.0f);
    t.range_m = t.r_ned_m.norm();
    closestApproach(t.r_ned_m, t.v_rel_ned_mps, t.tca_s, t.miss_m);
    // WHEN the corrected avoidance law runs
    const LawOutput out = avoidLaw(t, Vec3f::Zero(), degToRad(90.0f), LawParams{}, 5.0f);
    // THEN it moves south, away from the threat's closest-approach point
    CHECK(out.threat);
    CHECK(out.sp.v_ned_mps.x() < -0.5f);
}

TEST(PaperErrors, NetConditionsAreAlwaysTrue) {
    // GIVEN the paper's net branches and the target anywhere in the frame
    const LawParams lp;
    int evaluated = 0;
    for (int ix = -10; ix <= 10; ++ix) {
        for (int iy = -10; iy <= 10; ++iy) {
            const float x = 0.1f * static_cast<float>(ix);
            const float y = 0.1f * static_cast<float>(iy);
            CameraMeasurement m;
            m.valid = m.range_valid = true;
            m.centre_x = x;
            m.centre_y = y;
            m.p_cam_m = Vec3f(x * 3.0f, -y * 2.0f, 8.0f);
            const LawOutput out = paperLaw(m, 0.0f, true, lp);
            // THEN the "x" and "y" conditions hold every time, the last branch always wins,
            // and the vertical command is therefore always zero
            CHECK((out.paper_branches & kBranchNetX) != 0);
            CHECK((out.paper_branches & kBranchNetY) != 0);
            DOUBLES_EQUAL(0.0, out.sp.v_ned_mps.z(), 1e-6);
            ++evaluated;
        }
    }
    CHECK(evaluated > 400);
}

TEST(PaperErrors, PaperTrackingHasNoApproachWhileCorrectedCloses) {
    // GIVEN a target dead ahead at 10 m, heading north, net on board
    CameraMeasurement m;
    m.valid = m.range_valid = true;
    m.p_cam_m = Vec3f(0.0f, 0.0f, 10.0f);
    const LawParams lp;
    // WHEN the paper's tracking runs
    const LawOutput paper = paperLaw(m, 0.0f, true, lp);
    // THEN it commands nothing: n = -k1 sin(0) x_b = 0, e = k1 cos(0) * 0 = 0, d = 0
    DOUBLES_EQUAL(0.0, paper.sp.v_ned_mps.norm(), 1e-6);
    // AND the corrected law approaches along the LOS, inside the dead zone
    TargetState t;
    t.valid = true;
    t.r_ned_m = Vec3f(10.0f, 0.0f, 0.0f);
    t.range_m = 10.0f;
    t.last_meas = m;
    const LawOutput corr = trackLaw(t, 0.0f, lp);
    CHECK(corr.dead_zone);
    CHECK(corr.sp.v_ned_mps.x() > 1.0f);
}
