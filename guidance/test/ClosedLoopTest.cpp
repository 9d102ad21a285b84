// SPDX-License-Identifier: MIT
// Point-mass closed loops: ally and enemy as points, the law and the limits at 20 Hz, and a
// first-order velocity response of 0.3 s standing in for PX4's velocity controller.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "guidance/GuidanceLaw.hpp"
#include "guidance/SafetyLimits.hpp"
#include "guidance/Tracker.hpp"
#include "guidance/test/SyntheticScene.hpp"

// CppUTest last: its operator new macros must not reach the placement new in Eigen.
#include "CppUTest/TestHarness.h"

using namespace guidance;

namespace {

constexpr float kDt = 0.05f;  // 20 Hz
constexpr float kTau = 0.3f;  // velocity response
constexpr float kYawTau = 0.3f;

struct Body {
    Vec3f p;
    Vec3f v;
    float yaw;
};

struct LoopResult {
    float min_separation_m;
    float max_speed_mps;
    float max_accel_mps2;
};

// Truth-fed relative state, as a converged tracker would give it.
TargetState truthState(const Body& ally, const Body& enemy, const CameraModel& cam) {
    TargetState t;
    t.valid = true;
    t.r_ned_m = enemy.p - ally.p;
    t.v_target_ned_mps = enemy.v;
    t.v_rel_ned_mps = enemy.v - ally.v;
    t.range_m = t.r_ned_m.norm();
    closestApproach(t.r_ned_m, t.v_rel_ned_mps, t.tca_s, t.miss_m);
    VehicleState veh;
    veh.p_ned_m = ally.p;
    veh.q_body_to_ned = test::yawQuat(ally.yaw);
    const Vec3f p_cam = test::nedToCamera(enemy.p, veh, CameraParams{});
    if (p_cam.z() > 0.3f) {
        t.last_meas =
            positionCorrected(test::renderBox(cam, p_cam, 0.35f, 0.35f), cam, test::squareTable());
    }
    return t;
}

void advance(Body& ally, const Setpoint& sp, Body& enemy) {
    ally.v += (sp.v_ned_mps - ally.v) * (kDt / kTau);
    ally.p += ally.v * kDt;
    float dyaw = sp.yaw_rad - ally.yaw;
    while (dyaw > kPi) dyaw -= 2.0f * kPi;
    while (dyaw < -kPi) dyaw += 2.0f * kPi;
    ally.yaw += dyaw * (kDt / kYawTau);
    enemy.p += enemy.v * kDt;
}

LoopResult runAvoid(Body ally, Body enemy, float seconds) {
    const CameraModel cam(CameraParams{});
    const LawParams lp;
    SafetyLimits limits(LimitParams{});
    limits.reset(ally.v);
    LoopResult r{(enemy.p - ally.p).norm(), 0.0f, 0.0f};
    Vec3f prev = ally.v;
    for (float t = 0.0f; t < seconds; t += kDt) {
        const TargetState ts = truthState(ally, enemy, cam);
        const LawOutput law = avoidLaw(ts, ally.v, ally.yaw, lp, LimitParams{}.speed_max_mps);
        uint8_t flags = 0;
        const Setpoint sp = limits.apply(law.sp, ally.p, kDt, flags);
        r.max_speed_mps = std::fmax(r.max_speed_mps, sp.v_ned_mps.norm());
        r.max_accel_mps2 = std::fmax(r.max_accel_mps2, (sp.v_ned_mps - prev).norm() / kDt);
        prev = sp.v_ned_mps;
        advance(ally, sp, enemy);
        r.min_separation_m = std::fmin(r.min_separation_m, (enemy.p - ally.p).norm());
    }
    return r;
}

void report(const char* what, float value) {
    if (std::getenv("KESTREL_TEST_REPORT") != nullptr) {
        std::printf("\n  %s: %.2f\n", what, static_cast<double>(value));
    }
}

}  // namespace

TEST_GROUP(ClosedLoop){};

TEST(ClosedLoop, HeadOnAvoidanceKeepsThreeMetres) {
    // GIVEN the ally flying north at 5 m/s and an enemy 20 m ahead flying south at 7 m/s
    // (12 m/s closing, detected at 20 m, dead head-on)
    const Body ally{Vec3f(0.0f, 0.0f, -20.0f), Vec3f(5.0f, 0.0f, 0.0f), 0.0f};
    const Body enemy{Vec3f(20.0f, 0.0f, -20.0f), Vec3f(-7.0f, 0.0f, 0.0f), kPi};
    // WHEN the corrected avoidance law and the limits fly it at 20 Hz
    const LoopResult r = runAvoid(ally, enemy, 5.0f);
    report("closed-loop head-on min separation m", r.min_separation_m);
    // THEN the minimum separation is at least 3 m and no limit is broken
    CHECK(r.min_separation_m >= 3.0f);
    CHECK(r.max_speed_mps <= LimitParams{}.speed_max_mps + 1e-4f);
    CHECK(r.max_accel_mps2 <= LimitParams{}.accel_max_mps2 + 1e-3f);
}

TEST(ClosedLoop, OffsetAndVerticalEncountersAlsoClear) {
    // GIVEN threats passing slightly left, slightly below, and crossing at an angle
    const Body ally{Vec3f(0.0f, 0.0f, -20.0f), Vec3f(5.0f, 0.0f, 0.0f), 0.0f};
    const Body cases[] = {
        {Vec3f(20.0f, -1.0f, -20.0f), Vec3f(-7.0f, 0.0f, 0.0f), kPi},
        {Vec3f(20.0f, 0.0f, -19.0f), Vec3f(-7.0f, 0.0f, 0.0f), kPi},
        {Vec3f(16.0f, 12.0f, -20.0f), Vec3f(-2.0f, -6.0f, 0.0f), kPi},
    };
    for (const Body& enemy : cases) {
        // WHEN avoided
        const LoopResult r = runAvoid(ally, enemy, 6.0f);
        report("closed-loop offset/vertical/crossing min separation m", r.min_separation_m);
        // THEN each clears by 3 m
        CHECK(r.min_separation_m >= 3.0f);
    }
}

TEST(ClosedLoop, HeadOnAtAnyHeadingClears) {
    // GIVEN the head-on encounter flown toward east, south-west and north-west
    const float headings_deg[] = {90.0f, -135.0f, 300.0f};
    for (float h_deg : headings_deg) {
        const float h = degToRad(h_deg);
        const Vec3f fwd(std::cos(h), std::sin(h), 0.0f);
        const Vec3f alt(0.0f, 0.0f, -20.0f);
        const Body ally{alt, fwd * 5.0f, h};
        const Body enemy{alt + fwd * 20.0f, fwd * -7.0f, h + kPi};
        // WHEN avoided (the corrected law works in NED: no heading enters its geometry)
        const LoopResult r = runAvoid(ally, enemy, 5.0f);
        // THEN it clears by 3 m whatever the heading
        CHECK(r.min_separation_m >= 3.0f);
    }
}

TEST(ClosedLoop, WithoutTheLawTheHeadOnCollides) {
    // GIVEN the same head-on encounter and a law that only holds velocity (control case)
    Body ally{Vec3f(0.0f, 0.0f, -20.0f), Vec3f(5.0f, 0.0f, 0.0f), 0.0f};
    Body enemy{Vec3f(20.0f, 0.0f, -20.0f), Vec3f(-7.0f, 0.0f, 0.0f), kPi};
    float min_sep = 100.0f;
    for (float t = 0.0f; t < 3.0f; t += kDt) {
        Setpoint sp;
        sp.v_ned_mps = ally.v;
        advance(ally, sp, enemy);
        min_sep = std::fmin(min_sep, (enemy.p - ally.p).norm());
    }
    // THEN they meet: the avoidance test above measures the law, not the geometry
    CHECK(min_sep < 0.5f);
}

TEST(ClosedLoop, TrackedThreatThroughNoisyBoxesIsAvoided) {
    // GIVEN the head-on encounter seen through noisy boxes (1.5 px) and the tracker at 20 Hz
    const CameraParams cp;
    const CameraModel cam(cp);
    const LawParams lp;
    TrackerParams tp;
    Tracker trk(tp, cp, 2.0f);
    SafetyLimits limits(LimitParams{});
    std::mt19937 rng(77);
    Body ally{Vec3f(0.0f, 0.0f, -20.0f), Vec3f(5.0f, 0.0f, 0.0f), 0.0f};
    Body enemy{Vec3f(20.0f, 0.0f, -20.0f), Vec3f(-7.0f, 0.0f, 0.0f), kPi};
    limits.reset(ally.v);
    float min_sep = 100.0f;
    uint64_t t_us = 0;
    for (int k = 0; k < 100; ++k, t_us += 50000) {
        VehicleState veh;
        veh.time_us = t_us;
        veh.p_ned_m = ally.p;
        veh.v_ned_mps = ally.v;
        veh.q_body_to_ned = test::yawQuat(ally.yaw);
        const Vec3f p_cam = test::nedToCamera(enemy.p, veh, cp);
        CameraMeasurement m;
        if (p_cam.z() > 0.5f) {
            m = positionCorrected(test::renderBox(cam, p_cam, 0.35f, 0.35f, 1, 1.5f, &rng), cam,
                                  test::squareTable());
        }
        trk.step(veh, common::Span<const CameraMeasurement>(&m, m.valid ? 1u : 0u));
        const TargetState ts = trk.primary(veh);
        // WHEN the law flies on the tracker's estimate (hold velocity until confirmed)
        LawOutput law = avoidLaw(ts, ally.v, ally.yaw, lp, LimitParams{}.speed_max_mps);
        if (!law.valid) law.sp.v_ned_mps = ally.v;
        uint8_t flags = 0;
        const Setpoint sp = limits.apply(law.sp, ally.p, 0.05f, flags);
        advance(ally, sp, enemy);
        min_sep = std::fmin(min_sep, (enemy.p - ally.p).norm());
    }
    // THEN it still clears by 3 m
    report("closed-loop tracked head-on min separation m", min_sep);
    CHECK(min_sep >= 3.0f);
}

TEST(ClosedLoop, TrackingInterceptReachesCaptureRadius) {
    // GIVEN a hovering ally with a net and an enemy 15 m away, 3 m right, 1 m up, crossing
    // east at 2 m/s
    const CameraModel cam(CameraParams{});
    const LawParams lp;
    SafetyLimits limits(LimitParams{});
    Body ally{Vec3f(0.0f, 0.0f, -20.0f), Vec3f::Zero(), 0.0f};
    Body enemy{Vec3f(15.0f, 3.0f, -21.0f), Vec3f(0.0f, 2.0f, 0.0f), 0.0f};
    limits.reset(ally.v);
    float min_range = 100.0f;
    bool saw_dead_zone = false;
    // WHEN the corrected tracking law and limits fly it for 15 s
    for (float t = 0.0f; t < 15.0f && min_range > 1.0f; t += kDt) {
        const TargetState ts = truthState(ally, enemy, cam);
        const LawOutput law = trackLaw(ts, ally.yaw, lp);
        saw_dead_zone = saw_dead_zone || law.dead_zone;
        uint8_t flags = 0;
        const Setpoint sp = limits.apply(law.sp, ally.p, kDt, flags);
        advance(ally, sp, enemy);
        min_range = std::fmin(min_range, (enemy.p - ally.p).norm());
    }
    report("closed-loop intercept closest range m", min_range);
    // THEN it gets within the 1 m capture radius, having used the dead zone on the way
    CHECK(min_range <= 1.0f);
    CHECK(saw_dead_zone);
}
