// SPDX-License-Identifier: MIT
// The end of an encounter: a returned-from target is not engaged again, whether it comes back
// on its own track or on a new one, while another target is.
#include <cstdint>

#include "guidance/ModeManager.hpp"
#include "guidance/test/ModeHarness.hpp"

// CppUTest last: its operator new macros must not reach the placement new in Eigen.
#include "CppUTest/TestHarness.h"

using namespace guidance;
using guidance::test::Harness;
using guidance::test::kStepUs;

namespace {

// An encounter with target `id` that ended: engaged, no fresh detection until the return to the
// mission was requested and accepted, PX4 back in AUTO.MISSION.
void endEncounter(Harness& h, uint16_t id) {
    h.in.target_id = id;
    h.step();
    h.engage();
    h.see(false);
    CHECK(h.runUntilRequest(300));
    CHECK(h.last.request == ModeRequest::kMission);
    h.step(CommandResult::kAccepted);
    h.setMode(px4::kMainAuto, px4::kSubMission);
}

}  // namespace

TEST_GROUP(ModeManagerEncounter){};

TEST(ModeManagerEncounter, AReturnedFromTargetSeenAgainDoesNotReenterButAnotherTargetDoes) {
    // GIVEN an encounter with target 7 that ended in RETURN -> MISSION (accepted)
    Harness h;
    endEncounter(h, 7);
    CHECK(h.mm.state() == GncState::kMission);
    // WHEN the same target is detected again (a passed threat seen over the shoulder)
    h.see(true);
    for (int i = 0; i < 50; ++i) h.step();
    // THEN there is no second preroll for the same encounter
    CHECK(h.mm.state() == GncState::kMission);
    LONGS_EQUAL(1, h.mm.transitions(GncState::kMission, GncState::kPreroll));
    // AND a different target engages at once
    h.in.target_id = 8;
    h.step();
    CHECK(h.mm.state() == GncState::kPreroll);
    LONGS_EQUAL(2, h.mm.transitions(GncState::kMission, GncState::kPreroll));
}

TEST(ModeManagerEncounter, AfterAnEncounterANewTrackEngagesOnlyAsANominalThreatUntilTheSkyIsClear) {
    // GIVEN an encounter with target 7 that ended in RETURN -> MISSION, its track then lost
    Harness h;
    endEncounter(h, 7);
    h.lose();
    for (int i = 0; i < 10; ++i) h.step();
    // WHEN the passed threat is found again on a new track (9): receding on its estimated
    // speed, a threat only at the worst case of its still unknown speed
    h.in.target_id = 9;
    h.in.law.threat = true;
    h.in.law.threat_nominal = false;
    h.see(true);
    for (int i = 0; i < 50; ++i) h.step();
    // THEN it does not re-enter Offboard
    CHECK(h.mm.state() == GncState::kMission);
    LONGS_EQUAL(1, h.mm.transitions(GncState::kMission, GncState::kPreroll));
    // AND a target that closes on its estimated speed does
    h.in.law.threat_nominal = true;
    h.step();
    CHECK(h.mm.state() == GncState::kPreroll);
    // AND once the sky has been clear for t_R, any confirmed target engages again
    Harness g;
    endEncounter(g, 7);
    g.lose();
    for (int i = 0; i < 210; ++i) g.step();  // 2.1 s > t_R
    g.in.target_id = 9;
    g.in.law.threat = false;
    g.in.law.threat_nominal = false;
    g.see(true);
    g.step();
    CHECK(g.mm.state() == GncState::kPreroll);
}

TEST(ModeManagerEncounter, APassedThreatStillInViewHandsBackAfterPassedSecondsNotAfterTr) {
    // GIVEN kestrel avoiding a threat it keeps seeing
    Harness h;
    h.in.target_id = 7;
    h.step();
    h.engage();
    h.see(true);
    for (int i = 0; i < 20; ++i) h.step();
    CHECK(h.mm.state() == GncState::kAvoid);
    // WHEN the law calls it passed (opening, behind the resumed path), still detected
    h.in.law.threat = false;
    h.in.law.threat_nominal = false;
    h.in.law.passed = true;
    const uint64_t t_passed = h.in.time_us;
    // THEN it asks for the mission after passed_s (1 s), not before, without losing the target
    CHECK(h.runUntilRequest(300));
    CHECK(h.last.request == ModeRequest::kMission);
    const uint64_t waited_us = h.in.time_us - kStepUs - t_passed;
    CHECK(waited_us >= 1000000);
    CHECK(waited_us < 1000000 + 2 * kStepUs);
    // AND, still seen while PX4 switches, it does not go back to avoiding it
    h.step(CommandResult::kAccepted);
    h.setMode(px4::kMainAuto, px4::kSubMission);
    for (int i = 0; i < 50; ++i) h.step();
    CHECK(h.mm.state() == GncState::kMission);
    LONGS_EQUAL(1, h.mm.transitions(GncState::kMission, GncState::kPreroll));
    LONGS_EQUAL(1, h.mm.transitions(GncState::kAvoid, GncState::kReturn));
}

namespace {

// Engaged under `p` with a target the law calls passed for 4 s, still seen: the state after.
GncState stateAfterPassedFor4s(const Params& p) {
    Harness h(p);
    h.step();
    h.engage();
    h.in.law.passed = true;
    for (int i = 0; i < 400; ++i) CHECK(h.step().request == ModeRequest::kNone);
    return h.mm.state();
}

}  // namespace

TEST(ModeManagerEncounter, PassedMustHoldWithoutABreakAndNeverEndsTrackingOrThePaperProfile) {
    // GIVEN kestrel avoiding; the law says passed for 0.9 s, then closing again for a step
    Harness h;
    h.step();
    h.engage();
    h.in.law.passed = true;
    for (int i = 0; i < 90; ++i) h.step();
    h.in.law.passed = false;
    h.step();
    // WHEN it says passed again for 0.9 s
    h.in.law.passed = true;
    for (int i = 0; i < 90; ++i) CHECK(h.step().request == ModeRequest::kNone);
    // THEN it is still avoiding: the clock restarted at the break
    CHECK(h.mm.state() == GncState::kAvoid);
    // AND avd_passed_s 0 waits for t_R without a detection, as the paper does
    Params off;
    off.mode.passed_s = 0.0f;
    CHECK(stateAfterPassedFor4s(off) == GncState::kAvoid);
    // AND so does the paper profile
    Params paper;
    paper.profile = Profile::kPaper;
    CHECK(stateAfterPassedFor4s(paper) == GncState::kAvoid);
    // AND tracking with a net goes on (a passed flag there is not the track law's)
    Params net;
    net.has_net = true;
    CHECK(stateAfterPassedFor4s(net) == GncState::kTrack);
}
