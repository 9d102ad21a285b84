// SPDX-License-Identifier: MIT
// What the closed-loop suite needed from positioning, tracker and laws: a range from the
// reliable box side, one track per target, the primary target the detector still sees, a
// threat judged on the uncertain closing speed, an escape that keeps its side, and a track
// law that aligns with the net.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "guidance/CameraModel.hpp"
#include "guidance/GuidanceLaw.hpp"
#include "guidance/ParamTable.hpp"
#include "guidance/Pipeline.hpp"
#include "guidance/TargetPositioning.hpp"
#include "guidance/Tracker.hpp"
#include "guidance/test/SyntheticScene.hpp"

// CppUTest last: its operator new macros must not reach the placement new in Eigen.
#include "CppUTest/TestHarness.h"

using namespace guidance;

namespace {

constexpr uint64_t kScanUs = 50000;

PositioningParams flatQuadTable() {
    PositioningParams p;
    for (ClassSize& c : p.class_size) c = {0.35f, 0.1f};
    p.height_tilt_deg = 15.0f;
    return p;
}

VehicleState vehicleAt(uint64_t t_us) {
    VehicleState v;
    v.time_us = t_us;
    v.p_ned_m = Vec3f(0.0f, 0.0f, -20.0f);
    return v;
}

CameraMeasurement boxAt(const CameraModel& cam, const Vec3f& p_cam, float range_scale) {
    // A 0.35 x 0.35 box whose apparent size is scaled: range_scale 0.5 reads half the range.
    const BoxDetection b = test::renderBox(cam, p_cam, 0.35f / range_scale, 0.35f / range_scale);
    return positionCorrected(b, cam, test::squareTable());
}

void confirm(Tracker& trk, const CameraModel& cam, const Vec3f& p_cam, uint64_t& t_us) {
    for (int k = 0; k < 5; ++k, t_us += kScanUs) {
        const CameraMeasurement m = boxAt(cam, p_cam, 1.0f);
        trk.step(vehicleAt(t_us), common::Span<const CameraMeasurement>(&m, 1));
    }
}

// A target at r_ned_m moving at v_rel_ned_mps relative to the vehicle, its closing speed known
// to sigma_mps.
TargetState targetAt(const Vec3f& r_ned_m, const Vec3f& v_rel_ned_mps, float sigma_mps) {
    TargetState t;
    t.valid = true;
    t.id = 3;
    t.r_ned_m = r_ned_m;
    t.v_rel_ned_mps = v_rel_ned_mps;
    t.range_m = r_ned_m.norm();
    closestApproach(t.r_ned_m, t.v_rel_ned_mps, t.tca_s, t.miss_m);
    t.closing_sigma_mps = sigma_mps;
    return t;
}

TargetState headOn(float range_m, float closing_mps, float closing_sigma_mps) {
    return targetAt(Vec3f(range_m, 0.0f, 0.0f), Vec3f(-closing_mps, 0.0f, 0.0f), closing_sigma_mps);
}

}  // namespace

TEST_GROUP(Engagement){};

namespace {

float percentile(float* v, int n, float q) {
    std::sort(v, v + n);
    return v[static_cast<int>(q * static_cast<float>(n - 1))];
}

}  // namespace

TEST(Engagement, OracleLikeBoxesRangeWithinFivePercentMedianAndTheFilterBeatsOneFrame) {
    // GIVEN the simulator's quad (0.35 m span, box 0.1-0.2 m tall as it tilts) closing head-on
    // at 8 m/s from 24 m, boxes at 20 Hz with 1 px of noise on every edge, the sim's table
    const CameraParams cp;
    const CameraModel cam(cp);
    const PositioningParams pp = flatQuadTable();
    static float single[4000];
    static float filtered[4000];
    int ns = 0;
    int nf = 0;
    for (uint32_t seed = 1; seed <= 10; ++seed) {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<float> tilt(0.1f, 0.2f);
        Tracker trk(TrackerParams{}, cp, 2.0f);
        for (int k = 0; k < 60; ++k) {
            const float z = 24.0f - 0.4f * static_cast<float>(k);
            if (z < 2.0f) break;
            const Vec3f p_cam(0.3f, 0.1f, z);
            const BoxDetection b = test::renderBox(cam, p_cam, 0.35f, tilt(rng), 1, 1.0f, &rng);
            // WHEN each box is ranged and filtered
            const CameraMeasurement m = positionCorrected(b, cam, pp);
            const VehicleState veh = vehicleAt(static_cast<uint64_t>(k) * kScanUs);
            trk.step(veh, common::Span<const CameraMeasurement>(&m, 1));
            const float truth = p_cam.norm();
            if (truth > 20.0f || m.clipped) continue;
            single[ns++] = std::fabs(m.range_m - truth) / truth;
            const TargetState t = trk.primary(veh);
            if (t.valid) filtered[nf++] = std::fabs(t.range_m - truth) / truth;
        }
    }
    const float s50 = percentile(single, ns, 0.5f);
    const float s95 = percentile(single, ns, 0.95f);
    const float f50 = percentile(filtered, nf, 0.5f);
    const float f95 = percentile(filtered, nf, 0.95f);
    if (std::getenv("KESTREL_TEST_REPORT") != nullptr) {
        std::printf("\n  oracle-like range error 2-20 m: single frame median %.1f %% p95 %.1f %%,"
                    " filtered median %.1f %% p95 %.1f %% (%d / %d samples)\n",
                    100.0 * static_cast<double>(s50), 100.0 * static_cast<double>(s95),
                    100.0 * static_cast<double>(f50), 100.0 * static_cast<double>(f95), ns, nf);
    }
    // THEN the filtered range meets the 5 % median target and beats one frame (its p95 is
    // 11 %: the first second after confirmation at 20 m, before the range rate settles)
    CHECK(nf > ns / 2);
    CHECK(f50 <= 0.05f);
    CHECK(f95 <= 0.12f);
    CHECK(f50 < s50);
    CHECK(f95 < s95);
}

TEST(Engagement, FlatClassRangesFromTheWidthWhenTheTiltDoublesTheHeight) {
    // GIVEN a quad class 0.35 m wide, 0.1 m tall, seen at 12 m tilted (box 0.2 m tall)
    const CameraParams cp;
    const CameraModel cam(cp);
    const PositioningParams p = flatQuadTable();
    const BoxDetection b = test::renderBox(cam, Vec3f(0.0f, 0.0f, 12.0f), 0.35f, 0.2f);
    // WHEN it is positioned
    const CameraMeasurement m = positionCorrected(b, cam, p);
    // THEN the range is within 3 % (the area form gives 12 * sqrt(0.1 / 0.2) = 8.5 m)
    CHECK(m.range_valid);
    DOUBLES_EQUAL(12.0, m.range_m, 0.36);
    // AND with no tilt allowance a square class still weighs both sides (area form)
    const PositioningParams sq = test::squareTable();
    const BoxDetection s = test::renderBox(cam, Vec3f(0.0f, 0.0f, 12.0f), 0.35f, 0.7f);
    DOUBLES_EQUAL(12.0 * std::sqrt(0.5), positionCorrected(s, cam, sq).range_m, 0.1);
}

TEST(Engagement, ABoxOnTheTrackBearingWithAWildRangeJoinsTheTrack) {
    // GIVEN a confirmed track 20 m ahead
    const CameraParams cp;
    const CameraModel cam(cp);
    Tracker trk(TrackerParams{}, cp, 2.0f);
    uint64_t t_us = 0;
    const Vec3f p_cam(0.5f, 0.0f, 20.0f);
    confirm(trk, cam, p_cam, t_us);
    LONGS_EQUAL(1, trk.confirmedCount());
    // WHEN the same bearing reads a third of the range every other scan (noise-swollen boxes)
    for (int k = 0; k < 4; ++k, t_us += kScanUs) {
        const CameraMeasurement m = boxAt(cam, p_cam, k % 2 == 0 ? 0.35f : 1.0f);
        trk.step(vehicleAt(t_us), common::Span<const CameraMeasurement>(&m, 1));
    }
    // THEN no rival track is started, and the track did not jump to the wild range
    size_t live = 0;
    for (size_t i = 0; i < kTrackCapacity; ++i) {
        live += trk.track(i).status != TrackStatus::kFree ? 1u : 0u;
    }
    LONGS_EQUAL(1, live);
    CHECK(trk.primary(vehicleAt(t_us)).range_m > 15.0f);
}

TEST(Engagement, PrimaryIsTheNearestTrackTheDetectorStillSees) {
    // GIVEN two confirmed tracks, the nearer one at 10 m, the other at 25 m on another bearing
    const CameraParams cp;
    const CameraModel cam(cp);
    Tracker trk(TrackerParams{}, cp, 2.0f);
    uint64_t t_us = 0;
    const Vec3f near_cam(-2.0f, 0.0f, 10.0f);
    const Vec3f far_cam(6.0f, 0.0f, 25.0f);
    for (int k = 0; k < 5; ++k, t_us += kScanUs) {
        const CameraMeasurement m[2] = {boxAt(cam, near_cam, 1.0f), boxAt(cam, far_cam, 1.0f)};
        trk.step(vehicleAt(t_us), common::Span<const CameraMeasurement>(m, 2));
    }
    LONGS_EQUAL(2, trk.confirmedCount());
    CHECK(trk.primary(vehicleAt(t_us)).range_m < 15.0f);
    // WHEN only the far one is seen for 0.5 s (the near one coasts)
    for (int k = 0; k < 10; ++k, t_us += kScanUs) {
        const CameraMeasurement m = boxAt(cam, far_cam, 1.0f);
        trk.step(vehicleAt(t_us), common::Span<const CameraMeasurement>(&m, 1));
    }
    // THEN the primary is the far, live one, and it is fresh
    LONGS_EQUAL(2, trk.confirmedCount());
    const TargetState s = trk.primary(vehicleAt(t_us));
    CHECK(s.range_m > 20.0f);
    CHECK(s.fresh);
}

TEST(Engagement, AnUncertainClosingSpeedIsJudgedAsTheFastestItCouldBe) {
    // GIVEN a head-on target at 30 m read as closing at 2 m/s (its truth may be 12 m/s)
    const LawParams lp;
    const Vec3f v_own(5.0f, 0.0f, 0.0f);
    // WHEN the filter is sure of that speed, or only to 4 m/s (1 sigma)
    const LawOutput sure = avoidLaw(headOn(30.0f, 2.0f, 0.0f), v_own, 0.0f, lp, 5.0f);
    const LawOutput unsure = avoidLaw(headOn(30.0f, 2.0f, 4.0f), v_own, 0.0f, lp, 5.0f);
    // THEN only the uncertain one is a threat now (10 m/s at worst: 3 s to go)
    CHECK_FALSE(sure.threat);
    CHECK(unsure.threat);
    // AND the escape is across the LOS, to the right of a dead head-on threat
    CHECK(unsure.sp.v_ned_mps.y() > 1.0f);
    CHECK(unsure.sp.v_ned_mps.norm() <= 5.0f + 1e-3f);
}

TEST(Engagement, AThreatIsPassedOnlyOpeningBehindTheResumedPathAndNoThreatOnIt) {
    const LawParams lp;
    const Vec3f v_mission(4.0f, 0.0f, 0.0f);  // the mission flies north at 4 m/s
    const Vec3f v_escape(2.0f, 3.0f, 0.0f);   // what the escape flies now
    // GIVEN a head-on threat 15 m behind (south), flying south at 4 m/s: opening at 6-8 m/s
    const Vec3f behind(-15.0f, 1.0f, 0.0f);
    const Vec3f v_south = Vec3f(-4.0f, 0.0f, 0.0f);
    // WHEN the filter is sure of its speed (1 sigma 0.5 m/s), or not at all (1 sigma 4 m/s)
    const LawOutput sure = avoidLaw(targetAt(behind, v_south - v_escape, 0.5f), v_escape, 0.0f, lp,
                                    5.0f, nullptr, &v_mission);
    const LawOutput unsure = avoidLaw(targetAt(behind, v_south - v_escape, 4.0f), v_escape, 0.0f, lp,
                                      5.0f, nullptr, &v_mission);
    // THEN both are passed: 2 sigma faster, the unsure one closes at 2 m/s, 7.5 s away
    CHECK(sure.passed);
    CHECK_FALSE(sure.threat);
    CHECK(unsure.passed);
    // AND 8 m behind, the unsure one is not: at the worst case it could still hit in 4 s
    const Vec3f v_north(2.0f, 0.0f, 0.0f);
    const LawOutput near = avoidLaw(targetAt(Vec3f(-8.0f, 0.0f, 0.0f), v_south - v_north, 4.0f),
                                    v_north, 0.0f, lp, 5.0f, nullptr, &v_mission);
    CHECK(near.threat);
    CHECK_FALSE(near.passed);
    // AND a target still ahead on the mission's way is not passed, even read as receding fast
    // (a hovering target early in its track)
    const Vec3f ahead(30.0f, 0.5f, 0.0f);
    const LawOutput early = avoidLaw(targetAt(ahead, Vec3f(6.0f, 0.0f, 0.0f), 0.5f), v_escape, 0.0f,
                                     lp, 5.0f, nullptr, &v_mission);
    CHECK_FALSE(early.passed);
    // AND a threat behind that opens only because the escape outruns it is not passed: it
    // follows at 4.5 m/s, the escape flies 5 m/s, a slow mission 2 m/s (4 s to impact)
    const Vec3f v_follow(4.5f, 0.0f, 0.0f);
    const Vec3f v_fast(5.0f, 0.0f, 0.0f);
    const Vec3f v_slow_mission(2.0f, 0.0f, 0.0f);
    const TargetState follower = targetAt(Vec3f(-10.0f, 0.0f, 0.0f), v_follow - v_fast, 0.1f);
    CHECK_FALSE(avoidLaw(follower, v_fast, 0.0f, lp, 5.0f, nullptr, &v_slow_mission).passed);
    CHECK(avoidLaw(follower, v_fast, 0.0f, lp, 5.0f, nullptr, &v_fast).passed);  // were it 5
    // AND a hovering target left abeam, 26 m off the resumed path, is passed although flying
    // the mission again barely opens on it
    const Vec3f abeam(-1.0f, -26.0f, 0.0f);
    const Vec3f v_drift(0.0f, 2.0f, 0.0f);  // the escape drifts east, away from it
    CHECK(avoidLaw(targetAt(abeam, -v_drift, 0.5f), v_drift, 0.0f, lp, 5.0f, nullptr, &v_mission)
              .passed);
    // AND a vehicle that resumes hovering never calls a threat passed: it waits for t_R
    const Vec3f hover = Vec3f::Zero();
    CHECK_FALSE(avoidLaw(targetAt(behind, v_south - v_escape, 0.5f), v_escape, 0.0f, lp, 5.0f,
                         nullptr, &hover)
                    .passed);
    // AND a closing threat is never passed
    CHECK_FALSE(avoidLaw(headOn(15.0f, 6.0f, 0.5f), v_mission, 0.0f, lp, 5.0f).passed);
}

TEST(Engagement, TheClosingSpeedIsCappedNotTheOwnSpeedTowardARecedingThreat) {
    // GIVEN a target 15 m ahead flying the vehicle's way at 2 m/s, the vehicle at 5 m/s, the
    // closing speed known to 0.2 m/s: 3.4 m/s at the worst case, 4.4 s to go, dead ahead; the
    // range held for 3 s (the target holds off)
    const LawParams lp;
    const Vec3f v_own(5.0f, 0.0f, 0.0f);
    auto run = [&](const TargetState& target, uint64_t hold_us) {
        AvoidMemory mem;
        LawOutput out;
        for (uint64_t t_us = 1000000u; t_us <= 1000000u + hold_us; t_us += 50000u) {
            TargetState t = target;
            t.time_us = t_us;
            out = avoidLaw(t, v_own, 0.0f, lp, 5.0f, &mem, &v_own);
        }
        return out;
    };
    const TargetState receding = targetAt(Vec3f(15.0f, 0.0f, 0.0f), Vec3f(-3.0f, 0.0f, 0.0f), 0.2f);
    const LawOutput out = run(receding, 3100000u);
    // THEN it is a threat and the vehicle closes at the cap: 2 m/s plus the 1.6 m/s the target
    // recedes at, at the worst case (capping the own speed at 2 m/s would never close on it)
    CHECK(out.threat);
    DOUBLES_EQUAL(2.0f + 1.6f, out.sp.v_ned_mps.x(), 0.05f);
    CHECK(std::fabs(out.sp.v_ned_mps.y()) > 1.0f);  // and escapes across the LOS
    // AND before its range has held off, a recession read on the estimate alone adds nothing
    // (early in a track the filter has read a 12 m/s head-on target as receding at 10 m/s)
    DOUBLES_EQUAL(2.0f, run(receding, 0u).sp.v_ned_mps.x(), 0.05f);
    // AND a head-on threat adds nothing: the own speed toward it is the cap
    DOUBLES_EQUAL(2.0f, run(headOn(15.0f, 8.0f, 0.2f), 3100000u).sp.v_ned_mps.x(), 0.05f);
}

namespace {

// The avoid law at 20 Hz for duration_s on a target ahead flying north at 2 m/s, the vehicle
// at v_own (an escape held: 2 m/s north, 1 m/s east), the mission 5 m/s north; the range
// shrinks by shrink_mps (0: the target holds it off). The last setpoint, and the fastest
// northward one in *max_north_mps.
Vec3f trail(const Vec3f& r0, float shrink_mps, float duration_s, AvoidMemory& mem,
            float* max_north_mps = nullptr) {
    const LawParams lp;
    const Vec3f v_own(2.0f, 1.0f, 0.0f);
    const Vec3f v_mission(5.0f, 0.0f, 0.0f);
    const Vec3f v_target(2.0f, 0.0f, 0.0f);
    Vec3f sp = Vec3f::Zero();
    for (int k = 0; k * 0.05f <= duration_s; ++k) {
        const float t_s = static_cast<float>(k) * 0.05f;
        const Vec3f r = r0 * ((r0.norm() - shrink_mps * t_s) / r0.norm());
        TargetState t = targetAt(r, v_target - v_own, 1.3f);
        t.time_us = 1000000u + static_cast<uint64_t>(k) * 50000u;
        sp = avoidLaw(t, v_own, 0.0f, lp, 5.0f, &mem, &v_mission).sp.v_ned_mps;
        if (max_north_mps != nullptr && (k == 0 || sp.x() > *max_north_mps)) *max_north_mps = sp.x();
    }
    return sp;
}

}  // namespace

TEST(Engagement, BehindATargetThatHoldsItsRangeOffTheVehicleFliesItsMissionPastIt) {
    // GIVEN a vehicle trailing a 2 m/s target 27 m ahead, 10 m to the west of its track, with
    // the held escape of an early, uncertain closing speed (1.3 m/s sigma: the worst case
    // cannot tell the target recedes)
    const Vec3f ahead(25.0f, -10.0f, 0.0f);
    // WHEN the range holds for 2.9 s, THEN the law still holds the escape
    AvoidMemory early;
    const Vec3f held = trail(ahead, 0.0f, 2.9f, early);
    CHECK((held - Vec3f(2.0f, 1.0f, 0.0f)).norm() < 1e-3f);
    // WHEN it has held for 3 s, THEN the vehicle flies its mission's 5 m/s: flown, the target
    // passes over 5 m to the west even at the worst case
    AvoidMemory late;
    const Vec3f on = trail(ahead, 0.0f, 3.1f, late);
    CHECK((on - Vec3f(5.0f, 0.0f, 0.0f)).norm() < 1e-3f);
    // AND a target the filter reads as receding while its range shrinks (a head-on target
    // early in its track) never sends the vehicle on at its mission's speed
    AvoidMemory closing;
    float fastest_mps = 0.0f;
    (void)trail(ahead, 3.0f, 5.0f, closing, &fastest_mps);
    CHECK(fastest_mps < 2.5f);
    // AND right behind it, the vehicle flies on at the capped closing speed with an escape
    AvoidMemory behind;
    const Vec3f past = trail(Vec3f(25.0f, -0.5f, 0.0f), 0.0f, 3.1f, behind);
    const Vec3f u = Vec3f(25.0f, -0.5f, 0.0f).normalized();
    CHECK(past.dot(u) <= 2.0f + 1e-3f);
    CHECK(past.y() > 0.3f);  // away from the target, to the east
}

TEST(Engagement, TheWatchOnARangeHeldOffEndsWithTheTargetAndRestartsForAFartherOne) {
    // GIVEN the watch of the test above, held off after 3.1 s
    const LawParams lp;
    const Vec3f v_own(2.0f, 1.0f, 0.0f);
    const Vec3f v_mission(5.0f, 0.0f, 0.0f);
    const Vec3f v_target(2.0f, 0.0f, 0.0f);
    const Vec3f ahead(25.0f, -10.0f, 0.0f);
    auto at = [&](const Vec3f& r, uint64_t time_us, AvoidMemory& mem) {
        TargetState t = targetAt(r, v_target - v_own, 1.3f);
        t.time_us = time_us;
        return avoidLaw(t, v_own, 0.0f, lp, 5.0f, &mem, &v_mission).sp.v_ned_mps;
    };
    AvoidMemory mem;
    CHECK((trail(ahead, 0.0f, 3.1f, mem) - v_mission).norm() < 1e-3f);
    const uint64_t t_us = 1000000u + 63u * 50000u;
    // WHEN no target is seen for a tick, THEN the same geometry holds the escape again
    (void)avoidLaw(TargetState{}, v_own, 0.0f, lp, 5.0f, &mem, &v_mission);
    CHECK((at(ahead, t_us + 50000u, mem) - v_own).norm() < 1e-3f);
    // AND a target 40 % farther than the one watched (another one) restarts the watch
    AvoidMemory jump;
    (void)trail(ahead, 0.0f, 3.1f, jump);
    CHECK((at(ahead * 1.4f, t_us + 50000u, jump) - v_own).norm() < 1e-3f);
}

TEST(Engagement, TheEscapeKeepsItsSideWhileTheMissEstimateWanders) {
    // GIVEN an escape chosen to the left of a threat predicted to pass 2 m to the right
    const LawParams lp;
    AvoidMemory mem;
    TargetState t = headOn(20.0f, 10.0f, 0.5f);
    t.v_rel_ned_mps.y() = 1.0f;  // at 2 s to go: 2 m to the right (east)
    closestApproach(t.r_ned_m, t.v_rel_ned_mps, t.tca_s, t.miss_m);
    const LawOutput first = avoidLaw(t, Vec3f(5.0f, 0.0f, 0.0f), 0.0f, lp, 5.0f, &mem);
    CHECK(first.threat);
    CHECK(first.sp.v_ned_mps.y() < -0.5f);
    // WHEN noise moves the predicted miss 0.6 m to the left of us
    t.v_rel_ned_mps.y() = -0.3f;
    closestApproach(t.r_ned_m, t.v_rel_ned_mps, t.tca_s, t.miss_m);
    const LawOutput next = avoidLaw(t, first.sp.v_ned_mps, 0.0f, lp, 5.0f, &mem);
    // THEN it keeps escaping left; without memory it would swap to the right
    CHECK(next.sp.v_ned_mps.y() < -0.5f);
    const LawOutput stateless = avoidLaw(t, first.sp.v_ned_mps, 0.0f, lp, 5.0f);
    CHECK(stateless.sp.v_ned_mps.y() > next.sp.v_ned_mps.y());
}

TEST(Engagement, TheEscapeIsWeighedByTheClimbAndDescentTheVehicleHas) {
    // GIVEN a head-on threat at 20 m, closing at 10 m/s, predicted to pass 0.8 m/s * t below
    // and 0.5 m/s * t to the right: away from it is up and left, 1.6 times as much up
    const LawParams lp;
    TargetState below = headOn(20.0f, 10.0f, 0.5f);
    below.v_rel_ned_mps = Vec3f(-10.0f, 0.5f, 0.8f);
    closestApproach(below.r_ned_m, below.v_rel_ned_mps, below.tca_s, below.miss_m);
    const Vec3f v_own(5.0f, 0.0f, 0.0f);
    // WHEN every direction flies at the 5 m/s limit THEN the escape is 1.6 times as much up
    const LawOutput even = avoidLaw(below, v_own, 0.0f, lp, SpeedBudget(5.0f));
    CHECK(even.threat);
    CHECK(even.sp.v_ned_mps.y() < -0.1f);
    DOUBLES_EQUAL(1.6, even.sp.v_ned_mps.z() / even.sp.v_ned_mps.y(), 0.02);
    // WHEN the vehicle climbs at 3 m/s THEN the vertical part weighs 3/5 as much: more of the
    // escape goes sideways, where it flies faster
    const SpeedBudget own(5.0f, 3.0f, 1.5f);
    const LawOutput up = avoidLaw(below, v_own, 0.0f, lp, own);
    CHECK(up.sp.v_ned_mps.z() < 0.0f);
    DOUBLES_EQUAL(1.6 * 0.6, up.sp.v_ned_mps.z() / up.sp.v_ned_mps.y(), 0.02);
    // AND a threat passing above sends it down, at 1.5/5 of the weight
    TargetState above = below;
    above.v_rel_ned_mps.z() = -0.8f;
    closestApproach(above.r_ned_m, above.v_rel_ned_mps, above.tca_s, above.miss_m);
    const LawOutput down = avoidLaw(above, v_own, 0.0f, lp, own);
    CHECK(down.sp.v_ned_mps.z() > 0.0f);
    DOUBLES_EQUAL(-1.6 * 0.3, down.sp.v_ned_mps.z() / down.sp.v_ned_mps.y(), 0.02);
    // AND climb and descent at or over the speed limit weigh nothing less
    const LawOutput fast = avoidLaw(below, v_own, 0.0f, lp, SpeedBudget(5.0f, 8.0f, 8.0f));
    DOUBLES_EQUAL(1.6, fast.sp.v_ned_mps.z() / fast.sp.v_ned_mps.y(), 0.02);
}

TEST(Engagement, TrackLawClosesAVerticalOffsetFasterThanTheRange) {
    // GIVEN a target 4 m ahead and 1 m above, moving with us, centred in the image box
    TargetState t;
    t.valid = true;
    t.r_ned_m = Vec3f(4.0f, 0.0f, -1.0f);
    t.range_m = t.r_ned_m.norm();
    t.last_meas.valid = true;
    t.last_meas.centre_y = 0.3f;  // inside the paper's 40 % box
    const LawParams lp;
    // WHEN the track law runs
    const LawOutput out = trackLaw(t, 0.0f, lp);
    // THEN it climbs by more than the LOS approach alone (v_app * 1/4.1) and at k2 per metre
    const float los_only = -lp.approach_max_mps / t.range_m;
    CHECK(out.sp.v_ned_mps.z() < los_only - 1.0f);
    CHECK_FALSE(out.dead_zone);
}

TEST(Engagement, TrackLawCorrectsAFifthOfAMetreVerticallyNearTheNet) {
    // GIVEN a target 2 m ahead and 0.2 m below, moving with us and centred in the image box:
    // 0.2 m is two fifths of the way to the edge of the 1 m tall net, and the last metre is
    // flown on the track's prediction alone
    TargetState t;
    t.valid = true;
    t.r_ned_m = Vec3f(2.0f, 0.0f, 0.2f);
    t.range_m = t.r_ned_m.norm();
    t.last_meas.valid = true;
    t.last_meas.centre_y = -0.1f;
    const LawParams lp;
    // WHEN the track law runs
    const LawOutput out = trackLaw(t, 0.0f, lp);
    // THEN the vertical offset is corrected at k2 per metre (on top of the LOS approach's
    // share), not left to the dead zone
    const float v_app = lp.k_net * (t.range_m - lp.net_distance_m);  // within its clamp here
    const float los_share = v_app * 0.2f / t.range_m;
    DOUBLES_EQUAL(lp.k2 * 0.2f + los_share, out.sp.v_ned_mps.z(), 0.02);
    CHECK_FALSE(out.dead_zone);
    // AND a target within a few centimetres of the net's centre line still sits in the dead zone
    t.r_ned_m = Vec3f(2.0f, 0.0f, 0.05f);
    t.range_m = t.r_ned_m.norm();
    const LawOutput centred = trackLaw(t, 0.0f, lp);
    CHECK(centred.dead_zone);
    DOUBLES_EQUAL(0.0, centred.sp.v_ned_mps.z(), 1e-6);
}

namespace {

struct PitchingRun {
    uint16_t tracks_started;  // track ids the tracker gave out for one target
    float v_down_rms_mps;     // the primary's vertical velocity error
};

// A vehicle hovering 20 m up while pitching 10 degrees at 1 Hz (up to 63 deg/s, an escape's
// onset), a quad closing at 8 m/s from 30 m; every box shows the attitude of its capture time,
// which is 50 ms before processing give or take 25 ms (a frame waits for the next tick).
PitchingRun flyPitching(float time_sigma_s, uint32_t seed) {
    Params p;
    p.positioning = flatQuadTable();
    p.tracker.latency_s = 0.05f;
    p.tracker.time_sigma_s = time_sigma_s;
    Pipeline pipe(p);
    const CameraModel cam(p.camera);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> jitter_s(-0.025f, 0.025f);
    auto vehicleAtTime = [](float t_s) {
        VehicleState v = vehicleAt(static_cast<uint64_t>(t_s * 1e6f));
        const float pitch = 10.0f * kPi / 180.0f * std::sin(2.0f * kPi * t_s);
        v.q_body_to_ned = Quatf(rotationBodyToNed(0.0f, pitch, 0.0f));
        return v;
    };
    PitchingRun run{0, 0.0f};
    float sum_sq = 0.0f;
    int n = 0;
    for (int k = 20; k < 80; ++k) {  // 20 Hz, t = 1 .. 4 s
        const float t_s = 0.05f * static_cast<float>(k);
        const float t_capture = t_s - 0.05f + jitter_s(rng);
        const Vec3f target(38.0f - 8.0f * t_capture, 0.5f, -20.0f);
        const Vec3f p_cam = test::nedToCamera(target, vehicleAtTime(t_capture), p.camera);
        const BoxDetection b = test::renderBox(cam, p_cam, 0.35f, 0.1f, 1, 1.0f, &rng);
        pipe.onFrame(vehicleAtTime(t_s), common::Span<const BoxDetection>(&b, 1));
        for (size_t i = 0; i < kTrackCapacity; ++i) {
            const uint16_t id = pipe.tracker().track(i).id;
            if (id > run.tracks_started) run.tracks_started = id;
        }
        const TargetState s = pipe.tracker().primary(vehicleAtTime(t_s));
        if (s.valid && k >= 40) {
            sum_sq += s.v_target_ned_mps.z() * s.v_target_ned_mps.z();
            ++n;
        }
    }
    run.v_down_rms_mps = n > 0 ? std::sqrt(sum_sq / static_cast<float>(n)) : 1e9f;
    return run;
}

}  // namespace

TEST(Engagement, BoxesTakenWhileTheVehiclePitchesCarryTheTurnInTheirNoise) {
    // GIVEN 10 runs of a pitching vehicle whose boxes' capture times are known to 25 ms
    uint32_t tracks_modelled = 0;
    uint32_t tracks_unmodelled = 0;
    float v_modelled = 0.0f;
    float v_unmodelled = 0.0f;
    for (uint32_t seed = 1; seed <= 10; ++seed) {
        // WHEN the tracker weighs each box with the bearing error the turn implies, or not
        const PitchingRun with = flyPitching(0.015f, seed);
        const PitchingRun without = flyPitching(0.0f, seed);
        tracks_modelled += with.tracks_started;
        tracks_unmodelled += without.tracks_started;
        v_modelled += with.v_down_rms_mps / 10.0f;
        v_unmodelled += without.v_down_rms_mps / 10.0f;
    }
    if (std::getenv("KESTREL_TEST_REPORT") != nullptr) {
        std::printf("\n  pitching 63 deg/s, 25 ms timing: tracks for one target %u vs %u unmodelled, "
                    "vertical velocity RMS %.2f vs %.2f m/s\n", tracks_modelled, tracks_unmodelled,
                    static_cast<double>(v_modelled), static_cast<double>(v_unmodelled));
    }
    // THEN the target starts far fewer duplicate tracks (13 vs 26 for 10 runs; the rest come
    // from 30 % range noise at 30 m) and its vertical velocity stays calm (0.22 vs 0.68 m/s)
    CHECK(static_cast<float>(tracks_modelled) < 0.6f * static_cast<float>(tracks_unmodelled));
    CHECK(v_modelled < 0.5f * v_unmodelled);
}

namespace {

// A vehicle hovering and yawing at 60 deg/s while a quad hovers 25 m away; every frame reaches
// guidance 150 ms after its capture (a slow frame on the Pi). Returns the primary's bearing
// error at the end, in degrees, placing each frame at its capture time or at processing time.
float yawingBearingErrorDeg(bool give_capture_time) {
    Params p;
    p.positioning = flatQuadTable();
    Pipeline pipe(p);
    const CameraModel cam(p.camera);
    constexpr float kYawRate_radps = 60.0f * kPi / 180.0f;
    constexpr uint64_t kLatencyUs = 150000;
    auto vehicleAtTime = [](uint64_t t_us) {
        VehicleState v = vehicleAt(t_us);
        const float t_s = static_cast<float>(t_us) * 1e-6f;
        v.q_body_to_ned = test::yawQuat(-0.5f + kYawRate_radps * (t_s - 1.0f));
        return v;
    };
    const Vec3f target(25.0f, 0.0f, -20.0f);
    for (uint64_t k = 20; k < 40; ++k) {  // 20 Hz, t = 1 .. 2 s; the camera sweeps +-30 deg
        const uint64_t now_us = k * kScanUs;
        const uint64_t capture_us = now_us - kLatencyUs;
        const Vec3f p_cam = test::nedToCamera(target, vehicleAtTime(capture_us), p.camera);
        const BoxDetection b = test::renderBox(cam, p_cam, 0.35f, 0.1f);
        FrameInfo info;
        info.capture_us = give_capture_time ? capture_us : 0u;
        pipe.onFrame(vehicleAtTime(now_us), common::Span<const BoxDetection>(&b, 1), info);
    }
    const VehicleState veh = vehicleAtTime(40 * kScanUs);
    const TargetState s = pipe.tracker().primary(veh);
    if (!s.valid) return 1e9f;
    const Vec3f truth = target - veh.p_ned_m;
    const float cosine = s.r_ned_m.normalized().dot(truth.normalized());
    return std::acos(std::min(1.0f, cosine)) * 180.0f / kPi;
}

}  // namespace

TEST(Engagement, BoxesArePlacedWithTheVehicleStateAtTheirCaptureTime) {
    // GIVEN a yawing vehicle whose frames reach guidance 150 ms after capture
    // WHEN the frames carry their capture time, or do not (placed at processing time)
    const float with_deg = yawingBearingErrorDeg(true);
    const float without_deg = yawingBearingErrorDeg(false);
    if (std::getenv("KESTREL_TEST_REPORT") != nullptr) {
        std::printf("\n  yaw 60 deg/s, 150 ms frame latency: bearing error %.2f deg placed at capture time, "
                    "%.2f deg at processing time\n", static_cast<double>(with_deg), static_cast<double>(without_deg));
    }
    // THEN the capture-time placement keeps the bearing (9 deg of turn happen in between)
    CHECK(with_deg < 0.5f);
    CHECK(without_deg > 5.0f);
}

TEST(Engagement, FramesOlderThanTheHistoryOrFromTheFutureAreCounted) {
    // GIVEN a pipeline that has remembered a second of 20 Hz states
    Params p;
    p.positioning = flatQuadTable();
    Pipeline pipe(p);
    for (uint64_t k = 20; k < 40; ++k) pipe.onFrame(vehicleAt(k * kScanUs), common::Span<const BoxDetection>());
    CHECK_EQUAL(0u, pipe.framesOlderThanHistory());
    // WHEN one frame was taken 1 s before the oldest state and one is stamped after now
    FrameInfo old_frame, future_frame;
    old_frame.capture_us = 1 * kScanUs;
    future_frame.capture_us = 50 * kScanUs;
    pipe.onFrame(vehicleAt(40 * kScanUs), common::Span<const BoxDetection>(), old_frame);
    pipe.onFrame(vehicleAt(41 * kScanUs), common::Span<const BoxDetection>(), future_frame);
    // THEN each is counted, and both still ran as scans
    CHECK_EQUAL(1u, pipe.framesOlderThanHistory());
    CHECK_EQUAL(1u, pipe.framesFromTheFuture());
    CHECK_EQUAL(22u, pipe.framesSeen());
}

TEST(Engagement, TheDetectorIsToldWhereTheTargetWillBeInTheImage) {
    // GIVEN a pipeline that confirmed a quad 20 m ahead and 4 m to the right, level
    Params p;
    Pipeline pipe(p);
    const CameraModel cam(p.camera);
    const Vec3f target(20.0f, 4.0f, -20.0f);
    for (uint64_t k = 20; k < 26; ++k) {
        const VehicleState veh = vehicleAt(k * kScanUs);
        const BoxDetection b = test::renderBox(cam, test::nedToCamera(target, veh, p.camera), 0.35f, 0.098f);
        pipe.onFrame(veh, common::Span<const BoxDetection>(&b, 1));
    }
    // WHEN guidance predicts where to look
    const VehicleState veh = vehicleAt(26 * kScanUs);
    const Pipeline::LookPoint look = pipe.lookPoint(veh);
    // THEN it is where the camera sees the target, with the box width its class and range give
    const Vec2f px = cam.project(test::nedToCamera(target, veh, p.camera));
    CHECK(look.valid);
    DOUBLES_EQUAL(px.x() / cam.width(), look.u, 0.01);
    DOUBLES_EQUAL(px.y() / cam.height(), look.v, 0.01);
    DOUBLES_EQUAL(0.35f * cam.fx() / target.head<2>().norm() / cam.width(), look.side, 0.003);
    CHECK(pipe.windowsEnabled());
    CHECK_FALSE(pipe.searchWindowsEnabled());  // DET_WINDOWS 1 by default
    DOUBLES_EQUAL(1.0, pipe.windowZoom(), 0.0);   // DET_WIN_ZOOM 1: the camera's own pixels
    // AND with nothing tracked there is nowhere to look
    Pipeline empty(p);
    CHECK_FALSE(empty.lookPoint(veh).valid);
    // AND DET_WIN_ZOOM reaches the detector's hint through the pipeline, in its range only
    Params zoomed = p;
    CHECK(paramSet(zoomed, paramIndex("det_win_zoom"), 0.85f));
    DOUBLES_EQUAL(0.85, Pipeline(zoomed).windowZoom(), 1e-6);
    CHECK_FALSE(paramSet(zoomed, paramIndex("det_win_zoom"), 0.5f));
    DOUBLES_EQUAL(0.85, zoomed.detect_window_zoom, 1e-6);
}

namespace {

// A box of a quad at target_ned seen from veh, with the given score.
BoxDetection scoredBox(const Params& p, const Vec3f& target_ned, const VehicleState& veh, float score) {
    const CameraModel cam(p.camera);
    BoxDetection b = test::renderBox(cam, test::nedToCamera(target_ned, veh, p.camera), 0.35f, 0.098f);
    b.confidence = score;
    return b;
}

}  // namespace

TEST(Engagement, AWeakBoxBelowTheHorizonLeadsTheWindowButStartsNoTrack) {
    // GIVEN nothing tracked, and a box scored between CONF_LOOK (0.5) and CONF_GND (0.6, the
    // track threshold below the horizon) on a quad 15 m ahead and 4 m below the vehicle:
    // against the ground
    Params p;
    Pipeline pipe(p);
    const Vec3f target(15.0f, 2.0f, -16.0f);
    const VehicleState seen = vehicleAt(20 * kScanUs);
    const BoxDetection b = scoredBox(p, target, seen, 0.55f);
    pipe.onFrame(seen, common::Span<const BoxDetection>(&b, 1));
    // THEN the next window is pointed where the box was, as wide as it
    const VehicleState now = vehicleAt(21 * kScanUs);
    const Pipeline::LookPoint look = pipe.lookPoint(now);
    CHECK(look.valid);
    DOUBLES_EQUAL(0.5f * (b.x_min + b.x_max), look.u, 1e-6);
    DOUBLES_EQUAL(0.5f * (b.y_min + b.y_max), look.v, 1e-6);
    DOUBLES_EQUAL(b.x_max - b.x_min, look.side, 1e-6);
    CHECK_EQUAL(1u, pipe.leads());
    // AND the box is no measurement: no track, no proof of life for the mode manager
    for (size_t i = 0; i < kTrackCapacity; ++i) CHECK(pipe.tracker().track(i).status == TrackStatus::kFree);
    // AND 0.3 s later the lead is stale
    CHECK_FALSE(pipe.lookPoint(vehicleAt(20 * kScanUs + 350000)).valid);
}

TEST(Engagement, AWeakBoxOnTheSkyOrUnderTheLookThresholdLeadsNothing) {
    // GIVEN nothing tracked
    Params p;
    const VehicleState seen = vehicleAt(20 * kScanUs);
    const VehicleState now = vehicleAt(21 * kScanUs);
    // WHEN a 0.55 box is on a quad 15 m ahead and 4 m above the vehicle (against the sky, where
    // such boxes are mostly distant birds) THEN it leads nothing
    {
        Pipeline pipe(p);
        const BoxDetection b = scoredBox(p, Vec3f(15.0f, 2.0f, -24.0f), seen, 0.55f);
        pipe.onFrame(seen, common::Span<const BoxDetection>(&b, 1));
        CHECK_FALSE(pipe.lookPoint(now).valid);
        CHECK_EQUAL(0u, pipe.leads());
    }
    // WHEN the box below the horizon scores no more than CONF_LOOK THEN it leads nothing either
    {
        Pipeline pipe(p);
        const BoxDetection b = scoredBox(p, Vec3f(15.0f, 2.0f, -16.0f), seen, 0.5f);
        pipe.onFrame(seen, common::Span<const BoxDetection>(&b, 1));
        CHECK_FALSE(pipe.lookPoint(now).valid);
    }
    // WHEN CONF_LOOK is 1 (off) or the windows are off THEN a 0.55 box below it leads nothing
    Params off = p;
    off.positioning.confidence_look = 1.0f;
    Params no_windows = p;
    no_windows.detect_windows = 0;
    for (const Params* q : {&off, &no_windows}) {
        Pipeline pipe(*q);
        const BoxDetection b = scoredBox(*q, Vec3f(15.0f, 2.0f, -16.0f), seen, 0.55f);
        pipe.onFrame(seen, common::Span<const BoxDetection>(&b, 1));
        CHECK_FALSE(pipe.lookPoint(now).valid);
    }
}

TEST(Engagement, TheHorizonIsTheCameraRayInTheWorldNotTheImageCentre) {
    // GIVEN a camera pitched 10 degrees down on a level vehicle, and a 0.55 box 3 degrees above
    // the image centre: 7 degrees below the horizon
    Params p;
    p.camera.mount_pitch_deg = -10.0f;
    Pipeline pipe(p);
    const VehicleState seen = vehicleAt(20 * kScanUs);
    const float el = degToRad(-7.0f);
    const Vec3f below = seen.p_ned_m + Vec3f(std::cos(el), 0.0f, -std::sin(el)) * 20.0f;
    const BoxDetection b = scoredBox(p, below, seen, 0.55f);
    CHECK(0.5f * (b.y_min + b.y_max) < 0.5f);  // above the image centre
    pipe.onFrame(seen, common::Span<const BoxDetection>(&b, 1));
    // THEN it leads the window
    CHECK(pipe.lookPoint(vehicleAt(21 * kScanUs)).valid);
    // AND a tentative track, when there is one, takes the window from any lead
    Pipeline tracked(p);
    const Vec3f other = seen.p_ned_m + Vec3f(20.0f, -5.0f, 2.0f);
    const BoxDetection strong = scoredBox(p, other, seen, 0.9f);
    const BoxDetection weak = scoredBox(p, below, seen, 0.55f);
    const BoxDetection both[2] = {strong, weak};
    tracked.onFrame(seen, common::Span<const BoxDetection>(both, 2));
    const Pipeline::LookPoint look = tracked.lookPoint(vehicleAt(21 * kScanUs));
    CHECK(look.valid);
    DOUBLES_EQUAL(0.5f * (strong.x_min + strong.x_max), look.u, 0.01);
}

namespace {

bool anyTrack(const Pipeline& pipe) {
    for (size_t i = 0; i < kTrackCapacity; ++i) {
        if (pipe.tracker().track(i).status != TrackStatus::kFree) return true;
    }
    return false;
}

// One frame with one box of the given score on a quad at target_ned, into a fresh pipeline:
// did it start a track, and how many leads did it give.
struct OneBox {
    bool tracked;
    uint32_t leads;
};

OneBox oneBox(const Params& p, const Vec3f& target_ned, float score) {
    Pipeline pipe(p);
    const VehicleState seen = vehicleAt(20 * kScanUs);
    const BoxDetection b = scoredBox(p, target_ned, seen, score);
    pipe.onFrame(seen, common::Span<const BoxDetection>(&b, 1));
    return OneBox{anyTrack(pipe), pipe.leads()};
}

}  // namespace

TEST(Engagement, BelowTheHorizonABoxIsTrackedOverTheGroundThreshold) {
    // GIVEN the defaults: CONF_MIN 0.7, CONF_GND 0.6; a quad 4 m below the vehicle and one
    // 4 m above it, 15 m ahead
    Params p;
    const Vec3f ground(15.0f, 2.0f, -16.0f);
    const Vec3f sky(15.0f, 2.0f, -24.0f);
    // WHEN a 0.65 box is against the ground THEN it is a measurement (a track starts), no lead
    const OneBox low = oneBox(p, ground, 0.65f);
    CHECK_TRUE(low.tracked);
    CHECK_EQUAL(0u, low.leads);
    // WHEN the same score is against the sky THEN it starts nothing
    CHECK_FALSE(oneBox(p, sky, 0.65f).tracked);
    // WHEN CONF_GND is above CONF_MIN (0.8) THEN a 0.75 box below the horizon starts no track
    // but leads the window, and above the horizon (one threshold there: CONF_CONFIRM at
    // CONF_MIN) the same box is tracked
    Params strict = p;
    strict.positioning.confidence_ground = 0.8f;
    strict.positioning.confidence_confirm = strict.positioning.confidence_min;
    const OneBox strict_low = oneBox(strict, ground, 0.75f);
    CHECK_FALSE(strict_low.tracked);
    CHECK_EQUAL(1u, strict_low.leads);
    CHECK_TRUE(oneBox(strict, sky, 0.75f).tracked);
    // AND the paper's profile keeps its one threshold: the 0.65 box below the horizon is refused,
    // and leads the window as any box under CONF_MIN there does (the windows are both profiles')
    Params paper = p;
    paper.profile = Profile::kPaper;
    const OneBox paper_low = oneBox(paper, ground, 0.65f);
    CHECK_FALSE(paper_low.tracked);
    CHECK_EQUAL(1u, paper_low.leads);
}

namespace {

// A quad 15 m ahead and 4 m above the vehicle (on the sky), one box a scan from t = 1 s, the
// first `strong` of them scored 0.85 and the rest `later_score`: is the track confirmed after
// `scans` scans, and was the latest scan's box on it.
struct SkyTrack {
    bool confirmed;
    bool fresh;
};

SkyTrack skyTrack(const Params& p, int strong, float later_score, int scans) {
    Pipeline pipe(p);
    const Vec3f sky(15.0f, 2.0f, -24.0f);
    VehicleState veh;
    for (int k = 0; k < scans; ++k) {
        veh = vehicleAt(static_cast<uint64_t>(20 + k) * kScanUs);
        const BoxDetection b = scoredBox(p, sky, veh, k < strong ? 0.85f : later_score);
        pipe.onFrame(veh, common::Span<const BoxDetection>(&b, 1));
    }
    const TargetState t = pipe.tracker().primary(veh);
    return SkyTrack{t.valid && pipe.tracker().confirmedCount() == 1, t.valid && t.fresh};
}

}  // namespace

TEST(Engagement, OnTheSkyATrackStartsOverTheConfirmThresholdAndIsKeptOverTheTrackThreshold) {
    // GIVEN the defaults: CONF_MIN 0.7, CONF_CONFIRM 0.75, T_R_S 2 (the box is on the sky)
    Params p;
    // WHEN every box scores 0.72 THEN none starts a track, however many come
    CHECK_FALSE(skyTrack(p, 0, 0.72f, 40).confirmed);
    // WHEN one 0.85 box starts a candidate and 0.72 boxes follow THEN they do not confirm it
    CHECK_FALSE(skyTrack(p, 1, 0.72f, 5).confirmed);
    // WHEN three 0.85 boxes confirm it THEN 0.72 boxes keep it, fresh, for 4.5 s (20 Hz
    // scans), over twice T_R_S
    const SkyTrack kept = skyTrack(p, 3, 0.72f, 93);
    CHECK_TRUE(kept.confirmed);
    CHECK_TRUE(kept.fresh);
    // AND boxes under CONF_MIN (0.65) do not: the track coasts out after T_R_S
    CHECK_FALSE(skyTrack(p, 3, 0.65f, 93).confirmed);
    // WHEN CONF_CONFIRM is at CONF_MIN THEN 0.72 boxes alone start and confirm a track
    Params one = p;
    one.positioning.confidence_confirm = 0.7f;
    CHECK_TRUE(skyTrack(one, 0, 0.72f, 5).confirmed);
    // AND the paper's profile has its one threshold too
    Params paper = p;
    paper.profile = Profile::kPaper;
    CHECK_TRUE(skyTrack(paper, 0, 0.72f, 5).confirmed);
}
