// SPDX-License-Identifier: MIT
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "guidance/Tracker.hpp"
#include "guidance/test/SyntheticScene.hpp"

// CppUTest last: its operator new macros must not reach the placement new in Eigen.
#include "CppUTest/TestHarness.h"

using namespace guidance;

namespace {

constexpr uint64_t kScanUs = 100000;  // 10 Hz detection

CameraMeasurement measure(const CameraModel& cam, const CameraParams& cp, const Vec3f& p_target_ned,
                          const VehicleState& veh, float noise_px, std::mt19937* rng) {
    const Vec3f p_cam = test::nedToCamera(p_target_ned, veh, cp);
    const BoxDetection b = test::renderBox(cam, p_cam, 0.35f, 0.35f, 1, noise_px, rng);
    return positionCorrected(b, cam, test::squareTable());
}

VehicleState vehicleAt(uint64_t t_us) {
    VehicleState v;
    v.time_us = t_us;
    v.p_ned_m = Vec3f(0.0f, 0.0f, -20.0f);
    return v;
}

// The vehicle at scan k, flying at v_own from vehicleAt(0)'s position.
VehicleState flyingAt(uint64_t k, const Vec3f& v_own) {
    VehicleState v = vehicleAt(k * kScanUs);
    v.v_ned_mps = v_own;
    v.p_ned_m += v_own * (0.1f * static_cast<float>(k));
    return v;
}

// Closing speed along the line of sight (negative: opening).
float closingOf(const TargetState& s) { return -s.v_rel_ned_mps.dot(s.r_ned_m / s.range_m); }

void scan(Tracker& trk, const VehicleState& veh, const CameraMeasurement* m, size_t n) {
    trk.step(veh, common::Span<const CameraMeasurement>(m, n));
}

}  // namespace

TEST_GROUP(Tracker){};

TEST(Tracker, ConvergesOnConstantVelocityTargetAndBeatsSingleFrameNoise) {
    // GIVEN a moving, yawed vehicle with a tilted, offset camera and a constant-velocity target
    CameraParams cp;
    cp.mount_pitch_deg = 5.0f;
    cp.mount_x_m = 0.1f;
    cp.mount_z_m = 0.05f;
    const CameraModel cam(cp);
    Tracker trk(TrackerParams{}, cp, 2.0f);
    std::mt19937 rng(1234);
    const Vec3f p0(13.1f, 9.2f, -21.0f);
    const Vec3f vt(-1.0f, -0.5f, 0.1f);
    double sq_raw = 0.0;
    double sq_filt = 0.0;
    int n = 0;
    Vec3f v_err = Vec3f::Zero();
    double sq_v = 0.0;
    for (int k = 0; k < 60; ++k) {
        const float t = 0.1f * static_cast<float>(k);
        VehicleState veh;
        veh.time_us = static_cast<uint64_t>(k) * kScanUs;
        veh.v_ned_mps = Vec3f(0.5f, 0.3f, 0.0f);
        veh.p_ned_m = Vec3f(0.0f, 0.0f, -20.0f) + veh.v_ned_mps * t;
        veh.q_body_to_ned = test::yawQuat(degToRad(35.0f));
        const Vec3f pt = p0 + vt * t;
        // WHEN noisy boxes (1.5 px per edge) are filtered for 6 s
        const CameraMeasurement m = measure(cam, cp, pt, veh, 1.5f, &rng);
        CHECK(m.range_valid);
        scan(trk, veh, &m, 1);
        const TargetState s = trk.primary(veh);
        if (k >= 30) {
            CHECK(s.valid);
            const float true_range = (pt - veh.p_ned_m).norm();
            Vec3f z_ned;
            Mat3f r_ned;
            trk.measurementToNed(m, veh, z_ned, r_ned);
            const float raw_range = (z_ned - veh.p_ned_m).norm();
            sq_raw += static_cast<double>((raw_range - true_range) * (raw_range - true_range));
            sq_filt += static_cast<double>((s.range_m - true_range) * (s.range_m - true_range));
            v_err = s.v_target_ned_mps - vt;
            sq_v += static_cast<double>(v_err.squaredNorm());
            ++n;
        }
    }
    // THEN the filtered range error is well below the single-frame one and velocity converged
    const double rms_raw = std::sqrt(sq_raw / n);
    const double rms_filt = std::sqrt(sq_filt / n);
    const double rms_v = std::sqrt(sq_v / n);
    if (std::getenv("KESTREL_TEST_REPORT") != nullptr) {
        std::printf(
            "\n  tracker range rms single-frame %.3f m, filtered %.3f m, velocity %.3f m/s\n",
            rms_raw, rms_filt, rms_v);
    }
    CHECK(rms_raw > 0.1);
    CHECK(rms_filt < 0.7 * rms_raw);
    CHECK(rms_v < 0.6);
    LONGS_EQUAL(1, trk.confirmedCount());
}

TEST(Tracker, MeasurementChainRotatesThroughAttitudeAndMount) {
    // GIVEN a vehicle heading east, rolled, with a tilted and offset camera
    CameraParams cp;
    cp.mount_pitch_deg = -10.0f;
    cp.mount_y_m = 0.2f;
    const CameraModel cam(cp);
    Tracker trk(TrackerParams{}, cp, 2.0f);
    VehicleState veh = vehicleAt(0);
    veh.q_body_to_ned = Quatf(rotationBodyToNed(0.1f, -0.05f, degToRad(90.0f)));
    const Vec3f pt(1.0f, 12.0f, -19.0f);
    // WHEN a noise-free box is turned into NED
    const CameraMeasurement m = measure(cam, cp, pt, veh, 0.0f, nullptr);
    Vec3f z;
    Mat3f r;
    trk.measurementToNed(m, veh, z, r);
    // THEN it lands on the target (range error well under 1 %)
    CHECK((z - pt).norm() < 0.1f);
}

TEST(Tracker, GatingRejectsAnOutlier) {
    // GIVEN a confirmed stationary track at 10 m
    const CameraParams cp;
    const CameraModel cam(cp);
    Tracker trk(TrackerParams{}, cp, 2.0f);
    const Vec3f pt(10.0f, 0.0f, -20.0f);
    for (int k = 0; k < 10; ++k) {
        const VehicleState veh = vehicleAt(static_cast<uint64_t>(k) * kScanUs);
        const CameraMeasurement m = measure(cam, cp, pt, veh, 0.0f, nullptr);
        scan(trk, veh, &m, 1);
    }
    const VehicleState veh = vehicleAt(10 * kScanUs);
    const TargetState before = trk.primary(veh);
    // WHEN one measurement arrives 4 m to the side
    const CameraMeasurement outlier =
        measure(cam, cp, pt + Vec3f(0.0f, 4.0f, 0.0f), veh, 0.0f, nullptr);
    scan(trk, veh, &outlier, 1);
    const TargetState after = trk.primary(veh);
    // THEN the track ignores it (not updated, position unchanged) and the gate counts it
    CHECK(after.valid);
    LONGS_EQUAL(before.id, after.id);
    CHECK_FALSE(after.fresh);
    CHECK((after.r_ned_m - before.r_ned_m).norm() < 0.05f);
    LONGS_EQUAL(1, trk.gatedOut());
    LONGS_EQUAL(1, trk.confirmedCount());  // the outlier only started a tentative track
}

TEST(Tracker, MOfNConfirmsAndFailedCandidatesDie) {
    // GIVEN M = 3 of N = 5
    const CameraParams cp;
    const CameraModel cam(cp);
    Tracker trk(TrackerParams{}, cp, 2.0f);
    const Vec3f pt(8.0f, 1.0f, -20.0f);
    const CameraMeasurement none[1] = {};
    // WHEN hit, miss, hit
    VehicleState veh = vehicleAt(0);
    CameraMeasurement m = measure(cam, cp, pt, veh, 0.0f, nullptr);
    scan(trk, veh, &m, 1);
    veh = vehicleAt(kScanUs);
    scan(trk, veh, none, 0);
    veh = vehicleAt(2 * kScanUs);
    m = measure(cam, cp, pt, veh, 0.0f, nullptr);
    scan(trk, veh, &m, 1);
    // THEN still tentative after 2 hits
    LONGS_EQUAL(0, trk.confirmedCount());
    CHECK_FALSE(trk.primary(veh).valid);
    // AND the third hit in five scans confirms
    veh = vehicleAt(3 * kScanUs);
    m = measure(cam, cp, pt, veh, 0.0f, nullptr);
    scan(trk, veh, &m, 1);
    LONGS_EQUAL(1, trk.confirmedCount());

    // GIVEN a fresh candidate that is then missed three times
    Tracker trk2(TrackerParams{}, cp, 2.0f);
    veh = vehicleAt(0);
    m = measure(cam, cp, pt, veh, 0.0f, nullptr);
    scan(trk2, veh, &m, 1);
    for (int k = 1; k <= 3; ++k) scan(trk2, vehicleAt(static_cast<uint64_t>(k) * kScanUs), none, 0);
    // THEN it cannot reach 3 of 5 any more and is deleted
    LONGS_EQUAL(1, trk2.deleted());
    CHECK(trk2.track(0).status == TrackStatus::kFree);
}

TEST(Tracker, ABoxThatDoesNotConfirmNeitherStartsNorConfirmsButKeepsAConfirmedTrack) {
    const CameraParams cp;
    const CameraModel cam(cp);
    const Vec3f pt(10.0f, 1.0f, -20.0f);
    auto box = [&](uint64_t k, bool confirms) {
        CameraMeasurement m = measure(cam, cp, pt, vehicleAt(k * kScanUs), 0.0f, nullptr);
        m.confirms = confirms;
        return m;
    };
    // GIVEN M = 3 of N = 5, t_R = 2 s
    // WHEN only boxes that do not confirm come THEN no track starts
    Tracker weak(TrackerParams{}, cp, 2.0f);
    for (uint64_t k = 0; k < 10; ++k) {
        const CameraMeasurement m = box(k, false);
        scan(weak, vehicleAt(k * kScanUs), &m, 1);
    }
    CHECK(weak.track(0).status == TrackStatus::kFree);
    // WHEN one confirming box starts a candidate and four that do not follow THEN it is not
    // confirmed, and is deleted once 3 of 5 is out of reach
    Tracker cand(TrackerParams{}, cp, 2.0f);
    for (uint64_t k = 0; k < 5; ++k) {
        const CameraMeasurement m = box(k, k == 0);
        scan(cand, vehicleAt(k * kScanUs), &m, 1);
        LONGS_EQUAL(0, cand.confirmedCount());
    }
    LONGS_EQUAL(1, cand.deleted());
    // WHEN three confirming boxes confirm a track THEN 30 that do not keep it past t_R
    Tracker kept(TrackerParams{}, cp, 2.0f);
    for (uint64_t k = 0; k < 33; ++k) {
        const CameraMeasurement m = box(k, k < 3);
        scan(kept, vehicleAt(k * kScanUs), &m, 1);
    }
    LONGS_EQUAL(1, kept.confirmedCount());
    CHECK_TRUE(kept.primary(vehicleAt(32 * kScanUs)).fresh);
    LONGS_EQUAL(0, kept.deleted());
}

// A box ranged `factor` times the target's true range on the same bearing (a box that took in
// the horizon band reads the drone 2-3 times too near).
CameraMeasurement rangedOff(const CameraModel& cam, const CameraParams& cp, const Vec3f& pt,
                            const VehicleState& veh, float factor) {
    return measure(cam, cp, veh.p_ned_m + (pt - veh.p_ned_m) * factor, veh, 0.0f, nullptr);
}

// A hovering vehicle with the default camera and a fresh tracker, one scan at a time (the
// stack holds it: the tracker's fixed-size Eigen members keep their alignment there).
struct HoverScene {
    const CameraParams cp;
    const CameraModel cam{cp};
    Tracker trk{TrackerParams{}, cp, 2.0f};
    uint64_t k = 0;  // the next scan

    VehicleState veh() const { return vehicleAt(k * kScanUs); }
    // n scans, each with one noise-free box on pt.
    void hover(const Vec3f& pt, int n) {
        for (int i = 0; i < n; ++i, ++k) {
            const CameraMeasurement m = measure(cam, cp, pt, veh(), 0.0f, nullptr);
            scan(trk, veh(), &m, 1);
        }
    }
    // One scan with a box ranged `factor` times pt's range; the primary track after it.
    TargetState box(const Vec3f& pt, float factor) {
        const CameraMeasurement m = rangedOff(cam, cp, pt, veh(), factor);
        scan(trk, veh(), &m, 1);
        const TargetState s = trk.primary(veh());
        ++k;
        return s;
    }
};

TEST(Tracker, ARangeOutlierIsHeldToItsBearingUnlessThreeInARowAgree) {
    // GIVEN a confirmed track on a hovering target 10 m ahead
    HoverScene sc;
    const Vec3f pt(10.0f, 0.0f, -20.0f);
    for (int i = 0; i < 10; ++i) sc.box(pt, 1.0f);
    // WHEN boxes read it at half its range two at a time, broken by a fitting box, by one
    // that reads it at twice its range, and by a near one after that
    const float runs[] = {0.5f, 0.5f, 1.0f, 0.5f, 0.5f, 2.0f, 0.5f, 0.5f};
    for (float f : runs) {
        const TargetState s = sc.box(pt, f);
        // THEN each updates the track (fresh) but leaves its range where it was
        CHECK(s.fresh);
        DOUBLES_EQUAL(10.0, s.range_m, 0.3);
    }
    LONGS_EQUAL(0, sc.trk.reseeded());
    // WHEN a third near one comes in a row THEN the track is born again at its range, same id
    const uint16_t id = sc.trk.primary(sc.veh()).id;
    const TargetState s = sc.box(pt, 0.5f);
    LONGS_EQUAL(1, sc.trk.reseeded());
    LONGS_EQUAL(id, s.id);
    DOUBLES_EQUAL(5.0, s.range_m, 0.2);
    LONGS_EQUAL(1, sc.trk.confirmedCount());
}

TEST(Tracker, ARangeWithinTheBoxsOwnNoiseIsNotHeldEvenPastTheFactor) {
    // GIVEN a confirmed track on a hovering target 30 m ahead, its boxes about 6 px wide
    HoverScene sc;
    const Vec3f pt(30.0f, 0.0f, -20.0f);
    sc.hover(pt, 10);
    // WHEN three boxes in a row read it 1.6 times as far (4 px wide instead of 6: two pixels off)
    TargetState s;
    for (int i = 0; i < 3; ++i) s = sc.box(pt, 1.6f);
    // THEN they are weighed as boxes (the track moves out) and nothing is reseeded
    CHECK_TEXT(s.range_m > 31.0f && s.range_m < 45.0f, std::to_string(s.range_m).c_str());
    LONGS_EQUAL(0, sc.trk.reseeded());
}

TEST(Tracker, ARangeOffBoxOffTheTracksBearingIsNotHeldToIt) {
    // GIVEN a young track (three boxes) on a hovering target 13 m ahead
    HoverScene sc;
    const Vec3f pt(13.0f, 0.0f, -20.0f);
    sc.hover(pt, 3);
    // WHEN a box 3 degrees off its bearing reads 2.2 times its range, with the across-ray noise
    // of a vehicle pitching into an escape (so it falls inside the track's gate)
    const VehicleState veh = sc.veh();
    const float off_rad = degToRad(3.0f);
    const Vec3f far_off = veh.p_ned_m + Vec3f(std::cos(off_rad), std::sin(off_rad), 0.0f) * (2.2f * 13.0f);
    CameraMeasurement m = measure(sc.cam, sc.cp, far_off, veh, 0.0f, nullptr);
    m.cov_cam_m2(0, 0) += 0.36f;
    m.cov_cam_m2(1, 1) += 0.36f;
    scan(sc.trk, veh, &m, 1);
    CHECK(sc.trk.track(1).status == TrackStatus::kFree);  // it was taken as this track's
    // THEN it is weighed as a whole box, as before (the track moves out toward it), not held to
    // a bearing it is not on: a bearing-only update a few degrees off drags a young track along
    // its old ray toward the camera (in flight, a 13 m track to 1.7 m at 47 m/s)
    const TargetState s = sc.trk.primary(veh);
    CHECK(s.valid);
    CHECK_TEXT(s.range_m > 15.0f, std::to_string(s.range_m).c_str());
    LONGS_EQUAL(0, sc.trk.track(0).range_disagreements);
    LONGS_EQUAL(0, sc.trk.reseeded());
}

TEST(Tracker, AHeadOnTrackBornOnShortBoxesIsNotReadAsReceding) {
    // GIVEN the vehicle flying north at 4 m/s at a drone 38 m ahead flying south at 8 m/s,
    // whose first nine boxes take in the horizon and range it 2.5 times too near
    const CameraParams cp;
    const CameraModel cam(cp);
    Tracker trk(TrackerParams{}, cp, 2.0f);
    const Vec3f v_own(4.0f, 0.0f, 0.0f);
    const Vec3f v_target(-8.0f, 0.0f, 0.0f);
    const Vec3f p0(38.0f, 0.0f, -20.0f);
    auto vehAt = [&](uint64_t k) { return flyingAt(k, v_own); };
    auto targetAt = [&](uint64_t k) { return p0 + v_target * (0.1f * static_cast<float>(k)); };
    uint64_t k = 0;
    for (; k < 9; ++k) {
        const CameraMeasurement m = rangedOff(cam, cp, targetAt(k), vehAt(k), 0.4f);
        scan(trk, vehAt(k), &m, 1);
    }
    LONGS_EQUAL(1, trk.confirmedCount());
    // WHEN fitting boxes follow
    for (; k < 14; ++k) {
        const CameraMeasurement m = measure(cam, cp, targetAt(k), vehAt(k), 0.0f, nullptr);
        scan(trk, vehAt(k), &m, 1);
    }
    // THEN the track holds the drone's true range and reads it closing, not receding
    const VehicleState veh = vehAt(k - 1);
    const TargetState s = trk.primary(veh);
    const float true_range = (targetAt(k - 1) - veh.p_ned_m).norm();
    LONGS_EQUAL(1, trk.reseeded());
    DOUBLES_EQUAL(true_range, s.range_m, 0.1f * true_range);
    CHECK_TEXT(closingOf(s) > 2.0f, std::to_string(closingOf(s)).c_str());
    LONGS_EQUAL(1, trk.confirmedCount());
}

TEST(Tracker, AYoungTrackTakesNoRecessionFromABoxRangedFartherThanItsFirst) {
    // GIVEN a track born on a box that ranges a hovering target 30 m ahead at 19.5 m (one that
    // takes in the horizon)
    HoverScene sc;
    const Vec3f pt(30.0f, 0.0f, -20.0f);
    sc.box(pt, 0.65f);
    // WHEN the next box ranges it where it is, 1.5 times as far: within the noise of the two
    sc.box(pt, 1.0f);
    CHECK(sc.trk.track(1).status == TrackStatus::kFree);  // it was taken as this track's
    // THEN the track moves out toward the box but does not read the climb as the target
    // receding, and keeps its closing speed as unknown as it was at birth
    const TargetState s = sc.trk.stateOf(sc.trk.track(0), sc.veh());
    CHECK_TEXT(s.range_m > 21.0f, std::to_string(s.range_m).c_str());
    CHECK_TEXT(closingOf(s) > -0.5f, std::to_string(closingOf(s)).c_str());
    CHECK_TEXT(s.closing_sigma_mps > 0.9f * TrackerParams{}.init_speed_sigma_mps,
               std::to_string(s.closing_sigma_mps).c_str());
}

TEST(Tracker, AYoungTrackLearnsClosingAtOnceAndRecessionAfterASecond) {
    // GIVEN targets flying straight at the hovering vehicle, and straight away from it, at 6 m/s
    const Vec3f v_in(-6.0f, 0.0f, 0.0f);
    HoverScene in;
    HoverScene out;
    float closing_in_young = 0.0f;
    float closing_out_young = 0.0f;
    for (int i = 0; i < 20; ++i) {
        const float t_s = 0.1f * static_cast<float>(i);
        const TargetState s_in = in.box(Vec3f(30.0f, 0.0f, -20.0f) + v_in * t_s, 1.0f);
        const TargetState s_out = out.box(Vec3f(12.0f, 0.0f, -20.0f) - v_in * t_s, 1.0f);
        if (i == 9) {  // the last box of the first second
            closing_in_young = closingOf(s_in);
            closing_out_young = closingOf(s_out);
        }
    }
    // THEN within its first second the closing one reads as closing (the filter's own pace)
    // and the receding one not at all; a second later the receding one reads as receding
    CHECK_TEXT(closing_in_young > 2.5f, std::to_string(closing_in_young).c_str());
    CHECK_TEXT(closing_out_young > -0.5f, std::to_string(closing_out_young).c_str());
    const float closing_out = closingOf(out.trk.stateOf(out.trk.track(0), out.veh()));
    CHECK_TEXT(closing_out < -4.5f, std::to_string(closing_out).c_str());
}

TEST(Tracker, AYoungTrackReadAsClosingComesBackTowardHovering) {
    // GIVEN a young track born on a box that ranges a hovering target 20 m ahead at 28 m, so
    // that the fitting boxes after it read as the target closing
    HoverScene sc;
    const Vec3f pt(20.0f, 0.0f, -20.0f);
    sc.box(pt, 1.4f);
    float closing_max = 0.0f;
    for (int i = 0; i < 9; ++i) {
        (void)sc.box(pt, 1.0f);
        const float c = closingOf(sc.trk.stateOf(sc.trk.track(0), sc.veh()));
        closing_max = c > closing_max ? c : closing_max;
    }
    // THEN it reads closing at first and, within its first second, comes back toward hovering,
    // not past it: its boxes may take back a closing they set, not set it receding
    const float closing_end = closingOf(sc.trk.stateOf(sc.trk.track(0), sc.veh()));
    CHECK_TEXT(closing_max > 2.0f, std::to_string(closing_max).c_str());
    CHECK_TEXT(closing_end < 0.8f * closing_max, std::to_string(closing_end).c_str());
    CHECK_TEXT(closing_end > -0.5f, std::to_string(closing_end).c_str());
}

TEST(Tracker, AYoungTrackIsHeldOnItsRangeRateNotOnTheTargetsOwnSpeed) {
    // GIVEN the vehicle flying north at 6 m/s after a target 20 m ahead flying north at 4 m/s:
    // closing at 2 m/s, the target itself flying away from the camera
    const CameraParams cp;
    const CameraModel cam(cp);
    Tracker trk(TrackerParams{}, cp, 2.0f);
    const Vec3f v_own(6.0f, 0.0f, 0.0f);
    const Vec3f v_target(4.0f, 0.0f, 0.0f);
    VehicleState veh;
    for (uint64_t k = 0; k < 10; ++k) {
        veh = flyingAt(k, v_own);
        const Vec3f pt = Vec3f(20.0f, 0.0f, -20.0f) + v_target * (0.1f * static_cast<float>(k));
        const CameraMeasurement m = measure(cam, cp, pt, veh, 0.0f, nullptr);
        scan(trk, veh, &m, 1);
    }
    // THEN within its first second its boxes set the target flying away, not hovering: what
    // they may not do is read the track as opening
    const TargetState s = trk.stateOf(trk.track(0), veh);
    CHECK_TEXT(s.v_target_ned_mps.x() > 2.0f, std::to_string(s.v_target_ned_mps.x()).c_str());
    CHECK_TEXT(closingOf(s) > 1.0f && closingOf(s) < 4.0f, std::to_string(closingOf(s)).c_str());
}

TEST(Tracker, CoastsUpToTrAndThenDeletes) {
    // GIVEN a confirmed track and t_R = 2 s
    const CameraParams cp;
    const CameraModel cam(cp);
    Tracker trk(TrackerParams{}, cp, 2.0f);
    const Vec3f pt(12.0f, 0.0f, -20.0f);
    for (int k = 0; k < 5; ++k) {
        const VehicleState veh = vehicleAt(static_cast<uint64_t>(k) * kScanUs);
        const CameraMeasurement m = measure(cam, cp, pt, veh, 0.0f, nullptr);
        scan(trk, veh, &m, 1);
    }
    LONGS_EQUAL(1, trk.confirmedCount());
    // WHEN no detection comes for a while
    const CameraMeasurement none[1] = {};
    const uint64_t last_us = 4 * kScanUs;
    for (uint64_t t = last_us + kScanUs; t <= last_us + 2000000; t += kScanUs) {
        scan(trk, vehicleAt(t), none, 0);
    }
    // THEN it coasts through t_R ...
    LONGS_EQUAL(1, trk.confirmedCount());
    // ... and is deleted just after
    scan(trk, vehicleAt(last_us + 2000000 + kScanUs), none, 0);
    LONGS_EQUAL(0, trk.confirmedCount());
}

TEST(Tracker, ClosestApproachHeadOn) {
    // GIVEN a threat 20 m ahead closing at 12 m/s, head-on and with a 2 m lateral offset
    float tca = 0.0f;
    float miss = 0.0f;
    closestApproach(Vec3f(20.0f, 0.0f, 0.0f), Vec3f(-12.0f, 0.0f, 0.0f), tca, miss);
    // THEN closest approach is in 20/12 s with zero miss
    DOUBLES_EQUAL(20.0 / 12.0, tca, 1e-5);
    DOUBLES_EQUAL(0.0, miss, 1e-5);
    closestApproach(Vec3f(20.0f, 2.0f, 0.0f), Vec3f(-12.0f, 0.0f, 0.0f), tca, miss);
    DOUBLES_EQUAL(20.0 / 12.0, tca, 1e-5);
    DOUBLES_EQUAL(2.0, miss, 1e-5);
    // AND an opening target's closest approach is now
    closestApproach(Vec3f(20.0f, 2.0f, 0.0f), Vec3f(3.0f, 0.0f, 0.0f), tca, miss);
    DOUBLES_EQUAL(0.0, tca, 1e-6);
    DOUBLES_EQUAL(std::sqrt(404.0), miss, 1e-4);
}

TEST(Tracker, ClippedBoxStillUpdatesTheTrackByBearing) {
    // GIVEN a confirmed track on a target that then moves sideways to the frame edge
    const CameraParams cp;
    const CameraModel cam(cp);
    Tracker trk(TrackerParams{}, cp, 2.0f);
    const Vec3f pt(6.0f, 0.0f, -20.0f);
    for (int k = 0; k < 5; ++k) {
        const VehicleState veh = vehicleAt(static_cast<uint64_t>(k) * kScanUs);
        const CameraMeasurement m = measure(cam, cp, pt, veh, 0.0f, nullptr);
        scan(trk, veh, &m, 1);
    }
    // WHEN its box is clipped (bearing only)
    const VehicleState veh = vehicleAt(5 * kScanUs);
    CameraMeasurement m = measure(cam, cp, pt, veh, 0.0f, nullptr);
    m.clipped = true;
    m.range_valid = false;
    m.p_cam_m.normalize();
    scan(trk, veh, &m, 1);
    // THEN the track is updated (fresh) and keeps its range; no second track is started
    const TargetState s = trk.primary(veh);
    CHECK(s.valid);
    CHECK(s.fresh);
    DOUBLES_EQUAL(6.0, s.range_m, 0.2);
    CHECK(trk.track(1).status == TrackStatus::kFree);
}

TEST(Tracker, CapacityIsFixedAndCounted) {
    const CameraParams cp;
    const CameraModel cam(cp);
    Tracker trk(TrackerParams{}, cp, 2.0f);
    CameraMeasurement m[6];
    const VehicleState veh = vehicleAt(0);
    for (int i = 0; i < 6; ++i) {
        m[i] = measure(cam, cp, Vec3f(10.0f, -3.0f + 1.2f * static_cast<float>(i), -20.0f), veh,
                       0.0f, nullptr);
    }
    scan(trk, veh, m, 6);
    LONGS_EQUAL(2, trk.rejectedFull());
}

TEST(Tracker, AWindowScanThatDidNotLookAtATrackNeitherConfirmsNorCountsAgainstIt) {
    // GIVEN a candidate track on the left of the image (a target 8 m ahead, 3 m left)
    const CameraParams cp;
    const CameraModel cam(cp);
    Tracker trk(TrackerParams{}, cp, 2.0f);
    const Vec3f pt(8.0f, -3.0f, -20.0f);
    const CameraMeasurement none[1] = {};
    VehicleState veh = vehicleAt(0);
    CameraMeasurement m = measure(cam, cp, pt, veh, 0.0f, nullptr);
    scan(trk, veh, &m, 1);
    float u = 0.0f, v = 0.0f;
    CHECK(trk.imagePosition(trk.track(0), veh, u, v));
    CHECK(u < 0.4f);
    // WHEN five scans of a full-resolution window over the right half find nothing
    const ViewWindow right{0.5f, 0.25f, 1.0f, 0.75f};  // u0, v0, u1, v1
    for (uint64_t k = 1; k <= 5; ++k) trk.step(vehicleAt(k * kScanUs), common::Span<const CameraMeasurement>(none, 0), right);
    // THEN the candidate is still there with its one hit, as if those scans had not happened
    CHECK(trk.track(0).status == TrackStatus::kTentative);
    LONGS_EQUAL(1, trk.track(0).history);
    LONGS_EQUAL(1, trk.track(0).scans);
    // AND a window over it that misses it counts as a miss (three of them end the candidate)
    const ViewWindow left{0.0f, 0.25f, 0.5f, 0.75f};
    for (uint64_t k = 6; k <= 8; ++k) trk.step(vehicleAt(k * kScanUs), common::Span<const CameraMeasurement>(none, 0), left);
    CHECK(trk.track(0).status == TrackStatus::kFree);
    LONGS_EQUAL(1, trk.deleted());
}
