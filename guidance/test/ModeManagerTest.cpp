// SPDX-License-Identifier: MIT
#include <cmath>
#include <cstdint>
#include <cstring>

#include "guidance/ModeManager.hpp"
#include "guidance/test/ModeHarness.hpp"

// CppUTest last: its operator new macros must not reach the placement new in Eigen.
#include "CppUTest/TestHarness.h"

using namespace guidance;
using guidance::test::Harness;
using guidance::test::kStepUs;

TEST_GROUP(ModeManager){};

TEST(ModeManager, StartsOutOfCommandUntilArmedAndFlying) {
    Harness h;
    h.in.ap.armed = false;
    h.step();
    CHECK(h.mm.state() == GncState::kFailsafe);
    h.in.ap.armed = true;
    h.step();
    CHECK(h.mm.state() == GncState::kMission);
    CHECK_FALSE(h.last.stream);
}

TEST(ModeManager, CorrectedStreamsFromTheFirstBoxesAndAsksAtOnceOnConfirmation) {
    // GIVEN a vehicle on its mission whose detector has boxed something for 0.4 s that the
    // tracker has not confirmed yet
    Harness h;
    h.step();
    h.in.detection_recent = true;
    const uint64_t t0 = h.in.time_us;
    for (int i = 0; i < 40; ++i) CHECK(h.step().request == ModeRequest::kNone);
    // THEN the proof of life already runs at 20 Hz, and nothing is asked of PX4
    CHECK(h.mm.state() == GncState::kMission);
    LONGS_EQUAL(8, h.streamed);
    LONGS_EQUAL(0, h.requests);
    // WHEN the target is confirmed
    h.see();
    h.step();
    // THEN OFFBOARD is asked for in that same step: the stream has run for more than 0.3 s
    CHECK(h.last.request == ModeRequest::kOffboard);
    CHECK(h.mm.state() == GncState::kPreroll);
    CHECK(h.in.time_us - kStepUs - t0 >= 300000);
}

TEST(ModeManager, EarlyStreamStillMakesUpTheWholePreroll) {
    // GIVEN boxes for only 0.1 s before the target is confirmed
    Harness h;
    h.step();
    h.in.detection_recent = true;
    const uint64_t t0 = h.in.time_us;
    for (int i = 0; i < 10; ++i) h.step();
    h.see();
    // WHEN the manager runs until it asks for a mode
    CHECK(h.runUntilRequest(100));
    // THEN it asked 0.3 s after the stream began (not 0.3 s after the confirmation), with 6
    // setpoints streamed by then
    const uint64_t t_req = h.in.time_us - kStepUs;
    CHECK(t_req - t0 >= 300000);
    CHECK(t_req - t0 < 300000 + 2 * kStepUs);
    CHECK(h.streamed >= 6);
}

TEST(ModeManager, EarlyStreamStopsWithTheBoxesAndStaysOffInThePaperProfile) {
    // GIVEN boxes for 0.2 s that then stop
    Harness h;
    h.step();
    h.in.detection_recent = true;
    for (int i = 0; i < 20; ++i) h.step();
    CHECK(h.streamed > 0);
    h.in.detection_recent = false;
    // THEN the stream stops at once
    for (int i = 0; i < 50; ++i) CHECK_FALSE(h.step().stream);
    // AND a confirmation after that still waits out a full preroll
    h.see();
    const uint64_t t_seen = h.in.time_us;
    CHECK(h.runUntilRequest(100));
    CHECK(h.in.time_us - kStepUs - t_seen >= 300000);

    // GIVEN the paper profile (Algorithm 2's flow: confirmed, then preroll)
    Params p = Harness::makeParams(false);
    p.profile = Profile::kPaper;
    Harness paper(p);
    paper.step();
    paper.in.detection_recent = true;
    for (int i = 0; i < 50; ++i) CHECK_FALSE(paper.step().stream);
}

TEST(ModeManager, PrerollStreamsAt20HzForAtLeast300msBeforeAskingForOffboard) {
    // GIVEN a vehicle on its mission and a confirmed target
    Harness h;
    h.step();
    h.see();
    const uint64_t t0 = h.in.time_us;
    // WHEN the manager runs until it asks for a mode
    CHECK(h.runUntilRequest(100));
    const uint64_t t_req = h.in.time_us - kStepUs;
    // THEN it asked for OFFBOARD (main 6) only after >= 0.3 s and >= 6 streamed setpoints
    CHECK(h.last.request == ModeRequest::kOffboard);
    LONGS_EQUAL(px4::kMainOffboard, h.last.request_mode.main_mode);
    CHECK(t_req - t0 >= 300000);
    CHECK(h.streamed >= 6);
    CHECK(h.mm.state() == GncState::kPreroll);
    // AND the stream runs at 20 Hz (100 Hz steps, one second: 20 setpoints)
    const uint32_t before = h.streamed;
    for (int i = 0; i < 100; ++i) h.step();
    LONGS_EQUAL(20, h.streamed - before);
    LONGS_EQUAL(1, h.requests);  // and no second request while the first is outstanding
}

TEST(ModeManager, PaperPrerollStreamsZeroCorrectedHoldsVelocity) {
    Harness corrected;
    corrected.in.ap.v_ned_mps = Vec3f(4.0f, 0.0f, 0.0f);
    corrected.step();
    corrected.see();
    corrected.step();
    DOUBLES_EQUAL(4.0, corrected.last.sp.v_ned_mps.x(), 1e-4);
    Harness paper;
    paper.params.profile = Profile::kPaper;
    ModeManager mm(paper.params);
    paper.in.ap.v_ned_mps = Vec3f(4.0f, 0.0f, 0.0f);
    paper.in.target_confirmed = true;
    paper.in.target_fresh = true;
    (void)mm.step(paper.in);
    paper.in.time_us += 50000;
    const ModeOutput out = mm.step(paper.in);
    // set_velocity_ned(0, 0, 0), reached from 4 m/s within the acceleration limit
    CHECK(out.stream);
    CHECK(out.sp.v_ned_mps.x() < 4.0f);
}

namespace {
// Law output that is new every step; returns how often the streamed setpoint changed in 2 s
// and the shortest time between two changes.
void changingLaw(float t_d_s, int& changes, uint64_t& shortest_us) {
    Harness h;
    h.params.mode.t_d_s = t_d_s;
    h.params.limits.accel_max_mps2 = 20.0f;  // let the stream show the latch, not the ramp
    h.mm = ModeManager(h.params);
    h.step();
    h.engage();
    changes = 0;
    shortest_us = UINT64_MAX;
    bool have_prev = false;
    bool have_change = false;
    float prev = 0.0f;
    uint64_t last_change_us = 0;
    for (int i = 0; i < 200; ++i) {
        h.in.law.sp.v_ned_mps = Vec3f(0.0f, 0.01f * static_cast<float>(i), 0.0f);
        const uint64_t t = h.in.time_us;
        h.step();
        if (!h.last.stream) continue;
        const float y = h.last.sp.v_ned_mps.y();
        if (have_prev && y != prev && i >= 50) {  // after the engagement transient
            ++changes;
            if (have_change && t - last_change_us < shortest_us) shortest_us = t - last_change_us;
            last_change_us = t;
            have_change = true;
        }
        prev = y;
        have_prev = true;
    }
}
}  // namespace

TEST(ModeManager, AcceptedOffboardStreamsTheLawAndHoldsEachManoeuvreForTd) {
    // GIVEN kestrel avoiding and a law whose output changes every step
    int changes = 0;
    uint64_t shortest = 0;
    // WHEN T_D = 0.2 s
    changingLaw(0.2f, changes, shortest);
    // THEN each streamed manoeuvre is held for T_D before the next replaces it
    CHECK(changes >= 5);
    CHECK(changes <= 8);  // 1.5 s / 0.2 s
    CHECK(shortest >= 200000);
    // AND with T_D = 0 every 20 Hz setpoint follows the law
    changingLaw(0.0f, changes, shortest);
    CHECK(changes >= 25);  // every 50 ms setpoint
}

TEST(ModeManager, RefusedOffboardRetriesWithBackoffAndStatustext) {
    // GIVEN a preroll whose OFFBOARD requests PX4 refuses
    Harness h;
    h.step();
    h.see();
    CHECK(h.runUntilRequest(100));
    uint64_t last_req = h.in.time_us - kStepUs;
    const uint64_t expected_gap_ms[] = {500, 1000, 2000, 4000, 4000};
    for (uint64_t gap_ms : expected_gap_ms) {
        // WHEN refused (alternately TEMPORARILY_REJECTED and DENIED)
        h.step(gap_ms % 2000 == 0 ? CommandResult::kDenied : CommandResult::kTemporarilyRejected);
        CHECK(h.hasEvent(EventKind::kOffboardRefused));
        CHECK(h.last.events[0].severity == Severity::kWarning);
        LONGS_EQUAL(gap_ms, h.last.events[0].value);
        // THEN the next request comes only after the backoff, never in a tight loop
        CHECK(h.runUntilRequest(1000));
        const uint64_t t_req = h.in.time_us - kStepUs;
        CHECK(t_req - last_req >= gap_ms * 1000);
        CHECK(t_req - last_req <= gap_ms * 1000 + 2 * kStepUs);
        last_req = t_req;
    }
    CHECK(h.mm.state() == GncState::kPreroll);
    CHECK(h.last.stream || h.streamed > 100);  // the proof of life never stopped
}

TEST(ModeManager, CommandTimeoutRetriesLikeARefusal) {
    // GIVEN an OFFBOARD request that gets no ack
    Harness h;
    h.step();
    h.see();
    CHECK(h.runUntilRequest(100));
    const uint64_t t_first = h.in.time_us - kStepUs;
    // WHEN the link layer reports the timeout
    h.step(CommandResult::kTimeout);
    // THEN a STATUSTEXT says so and the request is repeated after the backoff
    CHECK(h.hasEvent(EventKind::kCommandTimeout));
    CHECK(h.runUntilRequest(100));
    CHECK(h.in.time_us - kStepUs - t_first >= 500000);
    CHECK(h.last.request == ModeRequest::kOffboard);
}

TEST(ModeManager, ClampedSetpointIsReported) {
    // GIVEN kestrel avoiding and a law asking for 20 m/s
    Harness h;
    h.step();
    h.engage();
    h.in.law.sp.v_ned_mps = Vec3f(20.0f, 0.0f, 0.0f);
    bool clamp_event = false;
    float max_speed = 0.0f;
    for (int i = 0; i < 200; ++i) {
        h.step();
        clamp_event = clamp_event || h.hasEvent(EventKind::kLimitClamp);
        if (h.last.stream) max_speed = std::fmax(max_speed, h.last.sp.v_ned_mps.norm());
    }
    // THEN no streamed setpoint exceeds 5 m/s and the clamp is reported
    CHECK(clamp_event);
    CHECK(max_speed <= 5.0f + 1e-4f);
    CHECK(h.mm.limits().count(0) > 0);
}

TEST(ModeManager, ExternalModeChangeStopsAtOnceAndStaysOutUntilLostAndFound) {
    // GIVEN kestrel commanding OFFBOARD
    Harness h;
    h.step();
    h.engage();
    h.step();
    // WHEN a pilot switches to POSCTL
    h.setMode(3, 0);
    const ModeOutput out = h.step();
    // THEN the stream stops in that same step and the manager stands off
    CHECK_FALSE(out.stream);
    CHECK(h.hasEvent(EventKind::kExternalModeChange));
    CHECK(h.mm.state() == GncState::kMission);
    CHECK(h.mm.lockedOut());
    // AND back on the mission with the same target in view it does not re-engage
    h.setMode(px4::kMainAuto, px4::kSubMission);
    for (int i = 0; i < 100; ++i) CHECK_FALSE(h.step().stream);
    // AND once the target is lost and found again it may
    h.lose();
    h.step();
    h.see();
    h.step();
    CHECK(h.mm.state() == GncState::kPreroll);
}

TEST(ModeManager, ModeChangeDuringPrerollStandsOff) {
    // GIVEN a preroll under way
    Harness h;
    h.step();
    h.see();
    h.step();
    CHECK(h.mm.state() == GncState::kPreroll);
    // WHEN the pilot takes over (POSCTL) before OFFBOARD is requested
    h.setMode(3, 0);
    const ModeOutput out = h.step();
    // THEN the stream stops, nothing is requested and the manager stays out
    CHECK_FALSE(out.stream);
    CHECK(out.request == ModeRequest::kNone);
    CHECK(h.mm.lockedOut());
    CHECK(h.mm.state() == GncState::kMission);
}

TEST(ModeManager, LateOffboardAckAfterLosingTheTargetReturnsCleanly) {
    // GIVEN an OFFBOARD request outstanding when the target is lost
    Harness h;
    h.step();
    h.see();
    CHECK(h.runUntilRequest(100));
    h.lose();
    h.step();
    CHECK(h.mm.state() == GncState::kMission);
    // WHEN PX4 accepts it after all
    h.step(CommandResult::kAccepted);
    // THEN the manager streams and asks for the mission back instead of leaving PX4 without
    // setpoints in OFFBOARD
    CHECK(h.mm.state() == GncState::kReturn);
    CHECK(h.last.request == ModeRequest::kMission);
    CHECK(h.last.stream);
}

TEST(ModeManager, NoDetectionForTrReturnsToMission) {
    // GIVEN kestrel avoiding, then detections stop (the track still coasts)
    Harness h;
    h.step();
    h.engage();
    h.see(false);
    const uint64_t t_last = h.in.time_us - kStepUs;
    // WHEN t_R (2 s) passes
    CHECK(h.runUntilRequest(300));
    // THEN it asks for AUTO.MISSION (4/4) after t_R, not before
    CHECK(h.last.request == ModeRequest::kMission);
    LONGS_EQUAL(px4::kMainAuto, h.last.request_mode.main_mode);
    LONGS_EQUAL(px4::kSubMission, h.last.request_mode.sub_mode);
    CHECK(h.in.time_us - kStepUs - t_last >= 2000000);
    CHECK(h.mm.state() == GncState::kReturn);
    // AND the stream goes on until PX4 accepts, then stops
    CHECK(h.step().stream || h.streamed > 0);
    h.step(CommandResult::kAccepted);
    h.setMode(px4::kMainAuto, px4::kSubMission);
    CHECK(h.mm.state() == GncState::kMission);
    // (a coasting track that is not seen again does not re-engage)
    for (int i = 0; i < 20; ++i) CHECK_FALSE(h.step().stream);
    LONGS_EQUAL(1, h.mm.transitions(GncState::kReturn, GncState::kMission));
}

TEST(ModeManager, RefusedReturnFallsBackToHold) {
    // GIVEN a return whose mission request is denied (no mission uploaded)
    Harness h;
    h.step();
    h.engage();
    h.lose();
    CHECK(h.runUntilRequest(300));
    CHECK(h.last.request == ModeRequest::kMission);
    // WHEN PX4 denies it
    h.step(CommandResult::kDenied);
    CHECK(h.hasEvent(EventKind::kMissionRefused));
    // THEN it asks for HOLD (AUTO.LOITER 4/3) in the same step, still streaming
    CHECK(h.last.request == ModeRequest::kHold);
    CHECK(h.mm.state() == GncState::kReturn);
    LONGS_EQUAL(px4::kSubLoiter, h.last.request_mode.sub_mode);
    h.step(CommandResult::kAccepted);
    CHECK(h.mm.state() == GncState::kMission);
}

TEST(ModeManager, FailsafeStopsCommanding) {
    const int kinds = 3;
    for (int k = 0; k < kinds; ++k) {
        // GIVEN kestrel commanding OFFBOARD
        Harness h;
        h.step();
        h.engage();
        h.step();
        CHECK(h.last.stream || h.streamed > 0);
        // WHEN the link is lost / the vehicle is disarmed / it has landed
        if (k == 0) h.in.ap.link_ok = false;
        if (k == 1) h.in.ap.armed = false;
        if (k == 2) h.in.ap.landed = true;
        // THEN nothing is streamed or asked for
        for (int i = 0; i < 50; ++i) {
            const ModeOutput out = h.step();
            CHECK_FALSE(out.stream);
            CHECK(out.request == ModeRequest::kNone);
        }
        CHECK(h.mm.state() == GncState::kFailsafe);
    }
}

namespace {

// Engaged under `p` (has_net picks TRACK or AVOID), then the law steps from hovering to `to`
// (4 m/s north unless given): the largest change between consecutive setpoints in m/s2, of the
// horizontal part only where `horizontal` is given, of the vertical part where `vertical` is,
// and whether a limit clamp was reported.
float largestSetpointAccel(const Params& p, bool& clamp_reported, const Vec3f& to = Vec3f(4.0f, 0.0f, 0.0f),
                           float* horizontal = nullptr, float* vertical = nullptr) {
    Harness h(p);
    h.in.law.sp.v_ned_mps = Vec3f::Zero();
    h.step();
    h.engage();
    for (int i = 0; i < 40; ++i) h.step();
    h.in.law.sp.v_ned_mps = to;
    clamp_reported = false;
    float worst = 0.0f;
    if (horizontal != nullptr) *horizontal = 0.0f;
    if (vertical != nullptr) *vertical = 0.0f;
    Vec3f prev = h.mm.limits().last();
    uint64_t prev_us = h.in.time_us;
    for (int i = 0; i < 300; ++i) {
        const uint64_t t_us = h.in.time_us;
        h.step();
        clamp_reported = clamp_reported || h.hasEvent(EventKind::kLimitClamp);
        if (!h.last.stream) continue;
        const float dt_s = static_cast<float>(t_us - prev_us) * 1e-6f;
        const Vec3f dv = h.last.sp.v_ned_mps - prev;
        worst = std::fmax(worst, dv.norm() / dt_s);
        if (horizontal != nullptr) *horizontal = std::fmax(*horizontal, dv.head<2>().norm() / dt_s);
        if (vertical != nullptr) *vertical = std::fmax(*vertical, std::fabs(dv.z()) / dt_s);
        prev = h.last.sp.v_ned_mps;
        prev_us = t_us;
    }
    CHECK((prev - to).norm() < 1e-3f);  // it gets there
    return worst;
}

}  // namespace

TEST(ModeManager, TrackingChangesItsSetpointGentlyAvoidingAtTheSafetyLimit) {
    // GIVEN the defaults: tracking at most 2 m/s2, the safety limit 5 m/s2
    Params track;
    track.has_net = true;
    Params avoid;
    bool clamp = false;
    // WHEN the law asks for 4 m/s at once
    // THEN tracking ramps at 2 m/s2 and reports no clamp (it is not a safety limit)
    const float a_track = largestSetpointAccel(track, clamp);
    CHECK(a_track <= 2.0f + 1e-3f);
    CHECK(a_track > 1.9f);
    CHECK_FALSE(clamp);
    // AND avoiding keeps the safety limit's 5 m/s2, reported as a clamp
    const float a_avoid = largestSetpointAccel(avoid, clamp);
    CHECK(a_avoid > 4.9f);
    CHECK(a_avoid <= 5.0f + 1e-3f);
    CHECK(clamp);
    // AND the paper profile, which the text gives no such ramp, keeps the safety limit's
    Params paper = track;
    paper.profile = Profile::kPaper;
    CHECK(largestSetpointAccel(paper, clamp) > 4.9f);
    // AND track_acc_mps2 0 leaves tracking to the safety limit
    track.mode.track_accel_mps2 = 0.0f;
    CHECK(largestSetpointAccel(track, clamp) > 4.9f);
}

TEST(ModeManager, TrackingRampsOnlyWhatTiltsTheVehicle) {
    // GIVEN tracking with the defaults (2 m/s2 ramp, 5 m/s2 safety limit)
    Params track;
    track.has_net = true;
    bool clamp = false;
    float horizontal = 0.0f;
    float vertical = 0.0f;
    // WHEN the law asks for a 1.5 m/s climb at once (thrust alone: nothing tilts)
    const float a_climb = largestSetpointAccel(track, clamp, Vec3f(0.0f, 0.0f, -1.5f), &horizontal, &vertical);
    // THEN the climb moves at the safety limit, not the ramp
    CHECK(vertical > 4.9f);
    CHECK(a_climb <= 5.0f + 1e-3f);
    // WHEN it asks for 4 m/s north and a 1.5 m/s climb together (braking beside a correction)
    const float a_both = largestSetpointAccel(track, clamp, Vec3f(4.0f, 0.0f, -1.5f), &horizontal, &vertical);
    // THEN the horizontal part still ramps at 2 m/s2, the vertical part does not wait for it
    CHECK(horizontal <= 2.0f + 1e-3f);
    CHECK(horizontal > 1.9f);
    CHECK(vertical > 4.0f);
    // AND the safety limit holds over the whole velocity
    CHECK(a_both <= 5.0f + 1e-3f);
}

TEST(ModeManager, NetReleaseSwitchesTrackToAvoidAtOnce) {
    // GIVEN kestrel tracking with a net
    Harness h(true);
    h.step();
    h.engage();
    h.step();
    CHECK(h.mm.state() == GncState::kTrack);
    // WHEN the net is released (MAVLink command) and the law follows the new state
    h.mm.setNet(false);
    h.in.law.mode = LawMode::kAvoid;
    h.step();
    // THEN the very next step avoids, and says so
    CHECK(h.mm.state() == GncState::kAvoid);
    CHECK(h.hasEvent(EventKind::kNetReleased));
    LONGS_EQUAL(1, h.mm.transitions(GncState::kTrack, GncState::kAvoid));
}

TEST(ModeManager, EveryTransitionIsReportedAndCounted) {
    Harness h;
    h.step();
    h.engage();
    h.lose();
    CHECK(h.runUntilRequest(300));
    h.step(CommandResult::kAccepted);
    // FAILSAFE->MISSION, MISSION->PREROLL, PREROLL->AVOID, AVOID->RETURN, RETURN->MISSION
    LONGS_EQUAL(5, h.mm.transitionTotal());
    LONGS_EQUAL(1, h.mm.transitions(GncState::kPreroll, GncState::kAvoid));
    Event e;
    e.kind = EventKind::kTransition;
    e.from = GncState::kPreroll;
    e.to = GncState::kAvoid;
    char text[50];
    const size_t n = formatEvent(e, text, sizeof text);
    STRCMP_EQUAL("kestrel: PREROLL -> AVOID", text);
    LONGS_EQUAL(std::strlen(text), n);
    // every message fits a STATUSTEXT
    for (int k = 0; k <= static_cast<int>(EventKind::kNetReleased); ++k) {
        e.kind = static_cast<EventKind>(k);
        e.value = 4000;
        CHECK(formatEvent(e, text, sizeof text) < 50);
    }
}
