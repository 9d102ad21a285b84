// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "guidance/GuidanceLaw.hpp"
#include "guidance/ModeTypes.hpp"
#include "guidance/Params.hpp"
#include "guidance/SafetyLimits.hpp"

namespace guidance {

constexpr size_t kMaxEventsPerStep = 4;

struct ModeInput {
    uint64_t time_us = 0;
    AutopilotState ap;
    bool target_confirmed = false;  // the tracker holds a confirmed track
    bool target_fresh = false;      // ... and this step's scan updated it (a detection)
    // The detector boxed something lately, confirmed as a target or not: the corrected
    // profile starts the proof-of-life stream then (see stepMission).
    bool detection_recent = false;
    uint16_t target_id = 0;         // the tracker's id of that target (lockout is per target)
    LawOutput law;                  // the law for the current net state (see hasNet())
    CommandResult cmd_result = CommandResult::kNone;  // for the outstanding request
};

struct ModeOutput {
    bool stream = false;  // send sp now (SET_POSITION_TARGET_LOCAL_NED)
    Setpoint sp;
    uint8_t limit_flags = 0;
    ModeRequest request = ModeRequest::kNone;  // issue DO_SET_MODE now
    Px4Mode request_mode{0, 0};
    Event events[kMaxEventsPerStep];
    size_t event_count = 0;
};

// The GNC switch: decides when kestrel commands PX4, what it streams and which mode it asks
// for. Pure logic: the firmware turns its outputs into MAVLink and feeds back the acks.
class ModeManager {
public:
    explicit ModeManager(const Params& p) noexcept;

    ModeOutput step(const ModeInput& in) noexcept;

    // Net state from the parameter or a MAVLink command. Releasing the net while tracking
    // switches to avoidance at once.
    void setNet(bool has_net) noexcept;
    bool hasNet() const noexcept { return m_hasNet; }

    GncState state() const noexcept { return m_state; }
    bool lockedOut() const noexcept { return m_lockout; }
    uint32_t transitions(GncState from, GncState to) const noexcept;
    uint32_t transitionTotal() const noexcept { return m_transitionTotal; }
    uint32_t droppedEvents() const noexcept { return m_droppedEvents; }
    const SafetyLimits& limits() const noexcept { return m_limits; }

private:
    void enter(GncState to, const ModeInput& in, ModeOutput& out) noexcept;
    Event* emit(ModeOutput& out, EventKind kind, Severity sev, uint32_t value) noexcept;
    void request(ModeRequest r, ModeOutput& out) noexcept;
    void lockOut(const ModeInput& in) noexcept;
    void handleResult(const ModeInput& in, ModeOutput& out) noexcept;
    void refused(const ModeInput& in, ModeOutput& out, EventKind kind) noexcept;
    void stepMission(const ModeInput& in, ModeOutput& out) noexcept;
    void warmStream(const ModeInput& in, ModeOutput& out) noexcept;
    void stepPreroll(const ModeInput& in, ModeOutput& out) noexcept;
    void stepCommanding(const ModeInput& in, ModeOutput& out) noexcept;
    void stepReturn(const ModeInput& in, ModeOutput& out) noexcept;
    void startStream(const ModeInput& in) noexcept;
    void stream(const ModeInput& in, const Setpoint& sp, ModeOutput& out) noexcept;
    bool externalChange(const ModeInput& in) const noexcept;
    bool passedNow(const ModeInput& in) const noexcept;
    bool threatPassed(const ModeInput& in) noexcept;
    Setpoint holdSetpoint(const ModeInput& in) const noexcept;
    GncState lawState() const noexcept { return m_hasNet ? GncState::kTrack : GncState::kAvoid; }

    Profile m_profile;
    ModeParams m_p;
    float m_tR_s;
    SafetyLimits m_limits;
    GncState m_state = GncState::kFailsafe;
    bool m_hasNet;
    bool m_netReleased = false;
    bool m_lockout = false;
    uint16_t m_lockoutId = 0;  // the target the lockout is for; another one may engage
    // An encounter ended and the sky has not been clear of confirmed targets for t_R since:
    // the corrected profile then engages again only a target its avoid law calls a threat.
    bool m_afterEncounter = false;
    bool m_skyClear = false;
    uint64_t m_skyClearSinceUs = 0;
    uint64_t m_enteredUs = 0;
    uint64_t m_lastFreshUs = 0;
    // Since when the avoid law has called the threat passed, without a break.
    bool m_passing = false;
    uint64_t m_passedSinceUs = 0;
    // Setpoint stream.
    bool m_streaming = false;
    // MISSION already streaming ahead of a confirmation (corrected profile), and since when.
    bool m_warm = false;
    uint64_t m_warmSinceUs = 0;
    uint64_t m_nextSendUs = 0;
    uint64_t m_lastSendUs = 0;
    uint32_t m_sentInState = 0;
    uint8_t m_prevLimitFlags = 0;
    // T_D: the manoeuvre being held and since when.
    Setpoint m_latched;
    bool m_haveLatch = false;
    uint64_t m_latchUs = 0;
    // Outstanding mode request and retry backoff.
    ModeRequest m_pending = ModeRequest::kNone;
    ModeRequest m_wanted = ModeRequest::kNone;  // what RETURN is asking for
    uint64_t m_retryAtUs = 0;
    float m_backoff_s = 0.0f;
    uint32_t m_retries = 0;
    bool m_seenOffboard = false;
    uint64_t m_offboardSinceUs = 0;
    uint32_t m_counts[kGncStateCount][kGncStateCount] = {};
    uint32_t m_transitionTotal = 0;
    uint32_t m_droppedEvents = 0;
};

}  // namespace guidance
