// SPDX-License-Identifier: MIT
// Test helper: a ModeManager on a flying vehicle with a target and a law output, stepped at
// 100 Hz, shared by the mode manager's suites.
#pragma once
#include <cstdint>

#include "guidance/ModeManager.hpp"

// CppUTest last: its operator new macros must not reach the placement new in Eigen.
#include "CppUTest/TestHarness.h"

namespace guidance {
namespace test {

constexpr uint64_t kStepUs = 10000;  // the manager runs at 100 Hz here; it streams at 20 Hz

// A flying vehicle on its mission, a target and an avoidance law output.
struct Harness {
    Params params;
    ModeManager mm;
    ModeInput in;
    uint32_t streamed = 0;
    uint32_t requests = 0;
    ModeOutput last;

    explicit Harness(bool has_net = false) : Harness(makeParams(has_net)) {}
    explicit Harness(const Params& p) : params(p), mm(params) {
        const bool has_net = p.has_net;
        in.ap.link_ok = true;
        in.ap.armed = true;
        in.ap.landed = false;
        setMode(px4::kMainAuto, px4::kSubMission);
        in.ap.p_ned_m = Vec3f(0.0f, 0.0f, -20.0f);
        in.law.valid = true;
        in.law.mode = has_net ? LawMode::kTrack : LawMode::kAvoid;
        in.law.sp.v_ned_mps = Vec3f(0.0f, 2.0f, 0.0f);
        in.law.threat = !has_net;  // the target is on a collision course
        in.law.threat_nominal = !has_net;
    }
    static Params makeParams(bool has_net) {
        Params p;
        p.has_net = has_net;
        return p;
    }
    void setMode(uint8_t main_mode, uint8_t sub_mode) {
        in.ap.main_mode = main_mode;
        in.ap.sub_mode = sub_mode;
    }
    // One step; cmd_result is delivered with it and then cleared.
    ModeOutput step(CommandResult r = CommandResult::kNone) {
        in.cmd_result = r;
        last = mm.step(in);
        in.cmd_result = CommandResult::kNone;
        in.time_us += kStepUs;
        if (last.stream) ++streamed;
        if (last.request != ModeRequest::kNone) ++requests;
        return last;
    }
    // Run until the manager asks for a mode (or give up after max_steps).
    bool runUntilRequest(int max_steps) {
        for (int i = 0; i < max_steps; ++i) {
            if (step().request != ModeRequest::kNone) return true;
        }
        return false;
    }
    void see(bool fresh = true) {
        in.target_confirmed = true;
        in.target_fresh = fresh;
    }
    void lose() {
        in.target_confirmed = false;
        in.target_fresh = false;
    }
    // Confirmed target -> PREROLL -> OFFBOARD accepted -> commanding.
    void engage() {
        see();
        step();
        CHECK(runUntilRequest(100));
        step(CommandResult::kAccepted);
        setMode(px4::kMainOffboard, 0);
    }
    bool hasEvent(EventKind k) const {
        for (size_t i = 0; i < last.event_count; ++i) {
            if (last.events[i].kind == k) return true;
        }
        return false;
    }
};

}  // namespace test
}  // namespace guidance
