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
