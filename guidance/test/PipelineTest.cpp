// SPDX-License-Identifier: MIT
// The whole chain (boxes -> positioning -> tracker -> law -> mode manager -> limits) against a
// small PX4 stand-in and point-mass vehicles, for both profiles.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "guidance/Pipeline.hpp"
#include "guidance/test/SyntheticScene.hpp"

// CppUTest last: its operator new macros must not reach the placement new in Eigen.
#include "CppUTest/TestHarness.h"

using namespace guidance;

namespace {

constexpr uint64_t kTickUs = 50000;  // guidance at 20 Hz, detection every other tick (10 Hz)
constexpr float kTau = 0.3f;

// Just enough PX4: mission flight at a set velocity, OFFBOARD only after a setpoint stream,
// acks one tick later, first-order velocity response to setpoints.
struct FakePx4 {
    AutopilotState ap;
    Vec3f v_mission{5.0f, 0.0f, 0.0f};
    Vec3f v_sp = Vec3f::Zero();
    float yaw_sp = 0.0f;
    uint64_t last_sp_us = 0;
    uint32_t sp_count = 0;
    CommandResult pending = CommandResult::kNone;
    Px4Mode pending_mode{0, 0};

    FakePx4() {
        ap.link_ok = ap.armed = true;
        ap.landed = false;
        ap.main_mode = px4::kMainAuto;
        ap.sub_mode = px4::kSubMission;
        ap.p_ned_m = Vec3f(0.0f, 0.0f, -20.0f);
        ap.v_ned_mps = v_mission;
    }
    CommandResult takeAck() {
        const CommandResult r = pending;
        if (r == CommandResult::kAccepted) {
            ap.main_mode = pending_mode.main_mode;
            ap.sub_mode = pending_mode.sub_mode;
        }
        pending = CommandResult::kNone;
        return r;
    }
    void handle(const ModeOutput& out, uint64_t t_us) {
        if (out.stream) {
            v_sp = out.sp.v_ned_mps;
            yaw_sp = out.sp.yaw_rad;
            last_sp_us = t_us;
            ++sp_count;
        }
        if (out.request != ModeRequest::kNone) {
            const bool offboard_ok = sp_count >= 5 && t_us - last_sp_us < 500000;
            pending = (out.request != ModeRequest::kOffboard || offboard_ok)
                          ? CommandResult::kAccepted
                          : CommandResult::kTemporarilyRejected;
            pending_mode = out.request_mode;
        }
    }
    void fly(float dt) {
        const bool offboard = ap.main_mode == px4::kMainOffboard;
        const Vec3f target = offboard ? v_sp : v_mission;
        ap.v_ned_mps += (target - ap.v_ned_mps) * (dt / kTau);
        ap.p_ned_m += ap.v_ned_mps * dt;
        if (offboard) ap.heading_rad += (yaw_sp - ap.heading_rad) * (dt / kTau);
    }
};

struct Encounter {
    float min_separation_m;
    bool engaged;
    float capture_range_m;
};

Encounter fly(Profile profile, bool has_net, const Vec3f& enemy_p0, const Vec3f& enemy_v,
              float seconds) {
    Params p;
    p.profile = profile;
    p.has_net = has_net;
    Pipeline g(p);
    FakePx4 px4;
    if (has_net) px4.v_mission = Vec3f::Zero(), px4.ap.v_ned_mps = Vec3f::Zero();
    const CameraModel cam(p.camera);
    std::mt19937 rng(5);
    Vec3f enemy = enemy_p0;
    Encounter e{1e9f, false, 1e9f};
    CommandResult ack = CommandResult::kNone;
    const int ticks = static_cast<int>(seconds / 0.05f);
    for (int k = 0; k < ticks; ++k) {
        VehicleState veh;
        veh.time_us = static_cast<uint64_t>(k) * kTickUs;
        veh.p_ned_m = px4.ap.p_ned_m;
        veh.v_ned_mps = px4.ap.v_ned_mps;
        veh.q_body_to_ned = test::yawQuat(px4.ap.heading_rad);
        if (k % 2 == 0) {
            const Vec3f p_cam = test::nedToCamera(enemy, veh, p.camera);
            BoxDetection b[1];
            size_t n = 0;
            if (p_cam.z() > 0.5f) {
                b[0] = test::renderBox(cam, p_cam, 0.35f, 0.35f, 1, 1.0f, &rng);
                n = (b[0].x_max > 0.0f && b[0].x_min < 1.0f && b[0].y_max > 0.0f &&
                     b[0].y_min < 1.0f)
                        ? 1u
                        : 0u;
            }
            g.onFrame(veh, common::Span<const BoxDetection>(b, n));
        }
        const ModeOutput out = g.onTick(px4.ap, veh, ack);
        e.engaged = e.engaged || g.modes().state() == GncState::kAvoid ||
                    g.modes().state() == GncState::kTrack;
        ack = px4.takeAck();
        px4.handle(out, veh.time_us);
        px4.fly(0.05f);
        enemy += enemy_v * 0.05f;
        e.min_separation_m = std::fmin(e.min_separation_m, (enemy - px4.ap.p_ned_m).norm());
    }
    e.capture_range_m = e.min_separation_m;
    return e;
}

void report(const char* what, float value) {
    if (std::getenv("KESTREL_TEST_REPORT") != nullptr)
        std::printf("\n  %s: %.2f\n", what, static_cast<double>(value));
}

}  // namespace

TEST_GROUP(Pipeline){};

TEST(Pipeline, CorrectedProfileAvoidsHeadOnThroughTheWholeChain) {
    // GIVEN the ally on its mission at 5 m/s north, an enemy 20 m ahead at 7 m/s south
    // WHEN the corrected pipeline detects, confirms, prerolls, switches to OFFBOARD and avoids
    const Encounter e =
        fly(Profile::kCorrected, false, Vec3f(20.0f, 0.0f, -20.0f), Vec3f(-7.0f, 0.0f, 0.0f), 4.0f);
    report("pipeline corrected head-on min separation m", e.min_separation_m);
    // THEN it engaged and stayed clear. The proof of life starts with the first box, so
    // confirmation (3 scans at 10 Hz) runs inside the 0.3 s preroll, which with the ack uses
    // 0.35 s of the 1.67 s to impact (0.6 s when the stream waited for the confirmation: 1.76 m).
    // In the 1.32 s left, 5 m/s^2 through a 0.3 s response can move the vehicle at most
    // a(T^2/2 - tau T + tau^2 (1 - e^(-T/tau))) = 2.8 m sideways, so this chain cannot reach
    // the 3 m that the law alone reaches (ClosedLoop).
    CHECK(e.engaged);
    CHECK(e.min_separation_m >= 2.4f);
}

TEST(Pipeline, NoHeapInTheWholeChain) {
    // GIVEN Eigen forbidden to allocate (EIGEN_RUNTIME_NO_MALLOC: an allocation asserts)
    Eigen::internal::set_is_malloc_allowed(false);
    // WHEN both profiles fly an avoidance and an interception
    const Encounter a =
        fly(Profile::kCorrected, false, Vec3f(20.0f, 0.0f, -20.0f), Vec3f(-7.0f, 0.0f, 0.0f), 3.0f);
    const Encounter b =
        fly(Profile::kPaper, true, Vec3f(12.0f, 2.0f, -21.0f), Vec3f(0.0f, 1.5f, 0.0f), 3.0f);
    Eigen::internal::set_is_malloc_allowed(true);
    // THEN they ran (no assertion fired) and engaged
    CHECK(a.engaged);
    CHECK(b.engaged);
}

TEST(Pipeline, PaperProfileRunsTheSameChain) {
    const Encounter e =
        fly(Profile::kPaper, false, Vec3f(20.0f, 0.0f, -20.0f), Vec3f(-7.0f, 0.0f, 0.0f), 4.0f);
    report("pipeline paper head-on min separation m", e.min_separation_m);
    // Head-on at heading 0, x_D ~ 0 and y_D ~ 0: Algorithm 2 commands (0, ~0, ~0) and the
    // vehicle stops in the threat's path
    CHECK(e.engaged);
    CHECK(e.min_separation_m < 1.0f);
}

TEST(Pipeline, CorrectedProfileInterceptsWithANet) {
    // GIVEN a hovering ally with a net and an enemy 12 m ahead crossing at 1.5 m/s
    const Encounter e =
        fly(Profile::kCorrected, true, Vec3f(12.0f, 2.0f, -21.0f), Vec3f(0.0f, 1.5f, 0.0f), 15.0f);
    report("pipeline corrected intercept closest range m", e.capture_range_m);
    // THEN it closes to the 1 m capture radius
    CHECK(e.engaged);
    CHECK(e.capture_range_m <= 1.0f);
}
