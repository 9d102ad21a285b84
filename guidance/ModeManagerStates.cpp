// SPDX-License-Identifier: MIT
// The per-state logic of ModeManager (transitions, timers and requests live here; the stream,
// the acks and the bookkeeping in ModeManager.cpp).
#include "guidance/ModeManager.hpp"

namespace guidance {
namespace {

uint64_t secondsToUs(float s) noexcept { return static_cast<uint64_t>(s * 1e6f + 0.5f); }

bool engageableMode(const AutopilotState& ap) noexcept {
    // kestrel only takes over from the autopilot's own automatic flight, never from a pilot
    // or from RTL/LAND: whoever chose those has more authority than a detection.
    return ap.main_mode == px4::kMainAuto &&
           (ap.sub_mode == px4::kSubMission || ap.sub_mode == px4::kSubLoiter);
}

}  // namespace

ModeOutput ModeManager::step(const ModeInput& in) noexcept {
    ModeOutput out;
    const bool unsafe = !in.ap.link_ok || !in.ap.armed || in.ap.landed;
    if (unsafe) {
        enter(GncState::kFailsafe, in, out);  // stop commanding: nothing streamed, nothing asked
        return out;
    }
    if (m_state == GncState::kFailsafe) enter(GncState::kMission, in, out);
    if (in.target_fresh) m_lastFreshUs = in.time_us;
    // Lost, or a different target: that one may engage.
    if (!in.target_confirmed || in.target_id != m_lockoutId) m_lockout = false;
    if (in.target_confirmed) {
        m_skyClear = false;
    } else if (!m_skyClear) {
        m_skyClear = true;
        m_skyClearSinceUs = in.time_us;
    } else if (in.time_us - m_skyClearSinceUs >= secondsToUs(m_tR_s)) {
        m_afterEncounter = false;
    }
    handleResult(in, out);
    if (m_state != GncState::kTrack) m_netReleased = false;  // only a tracking vehicle drops out
    switch (m_state) {
        case GncState::kMission:
            stepMission(in, out);
            break;
        case GncState::kPreroll:
            stepPreroll(in, out);
            break;
        case GncState::kAvoid:
        case GncState::kTrack:
            stepCommanding(in, out);
            break;
        case GncState::kReturn:
            stepReturn(in, out);
            break;
        case GncState::kFailsafe:
            break;
    }
    return out;
}

void ModeManager::stepMission(const ModeInput& in, ModeOutput& out) noexcept {
    // Engage on a fresh detection of a confirmed target, not on a track that only coasts.
    // After an encounter the passed threat is often seen again, receding, as the vehicle
    // turns back to its mission; its track is new (the old one coasted out), so the lockout by
    // id does not hold it. Until the sky has been clear for t_R, a target engages again only
    // if the avoid law judges it a threat on its estimated closing speed (the worst case is
    // always a threat for a new track); a net always engages: tracking is the point.
    const bool passed = m_afterEncounter && m_profile == Profile::kCorrected && !m_hasNet &&
                        in.law.valid && in.law.mode == LawMode::kAvoid && !in.law.threat_nominal;
    if (in.target_confirmed && in.target_fresh && !m_lockout && !passed && engageableMode(in.ap)) {
        enter(GncState::kPreroll, in, out);
        stepPreroll(in, out);
        return;
    }
    warmStream(in, out);
}

void ModeManager::warmStream(const ModeInput& in, ModeOutput& out) noexcept {
    // Corrected: the proof of life starts with the first boxes, before the tracker has
    // confirmed a target. PX4 ignores setpoints outside OFFBOARD, so the stream changes
    // nothing while the mission flies, but a target confirmed after 0.3 s of it is asked
    // for at once: at 12 m/s closing, the paper's 0.3 s preroll is 3.6 m of the 17 m an
    // escape needs. The paper profile keeps its preroll after the confirmation.
    const bool want = m_profile == Profile::kCorrected && in.detection_recent && !m_lockout &&
                      engageableMode(in.ap);
    if (!want) {
        m_warm = false;
        m_streaming = false;
        return;
    }
    if (!m_warm) {
        m_warm = true;
        m_warmSinceUs = in.time_us;
        m_sentInState = 0;  // MISSION counts only this stream's setpoints, for PREROLL
        startStream(in);
    }
    stream(in, holdSetpoint(in), out);
}

void ModeManager::stepPreroll(const ModeInput& in, ModeOutput& out) noexcept {
    if (!in.target_confirmed) {
        enter(GncState::kMission, in, out);  // never got OFFBOARD: just stop streaming
        return;
    }
    if (!engageableMode(in.ap) && in.ap.main_mode != px4::kMainOffboard) {
        // Someone else changed the mode before OFFBOARD was ours: stand off this encounter.
        emit(out, EventKind::kExternalModeChange, Severity::kWarning, in.ap.main_mode);
        lockOut(in);
        enter(GncState::kMission, in, out);
        return;
    }
    stream(in, holdSetpoint(in), out);
    // PX4 needs the proof-of-life stream before it accepts OFFBOARD.
    const uint32_t needed = static_cast<uint32_t>(m_p.preroll_s * m_p.stream_rate_hz + 0.5f);
    const bool long_enough = in.time_us - m_enteredUs >= secondsToUs(m_p.preroll_s);
    if (m_pending == ModeRequest::kNone && long_enough && m_sentInState >= needed &&
        in.time_us >= m_retryAtUs) {
        request(ModeRequest::kOffboard, out);
    }
}

void ModeManager::stepCommanding(const ModeInput& in, ModeOutput& out) noexcept {
    if (externalChange(in)) {
        // A pilot or the GCS took the vehicle: stop at once, and stay out of this encounter.
        emit(out, EventKind::kExternalModeChange, Severity::kWarning, in.ap.main_mode);
        lockOut(in);
        enter(GncState::kMission, in, out);
        return;
    }
    if (in.ap.main_mode == px4::kMainOffboard) m_seenOffboard = true;
    if (m_netReleased && m_state == GncState::kTrack) {
        emit(out, EventKind::kNetReleased, Severity::kNotice, 0);
        enter(GncState::kAvoid, in, out);  // drops the held tracking manoeuvre too
    } else if (m_state != lawState()) {
        enter(lawState(), in, out);
    }
    m_netReleased = false;
    if (!in.target_confirmed || in.time_us - m_lastFreshUs >= secondsToUs(m_tR_s) ||
        threatPassed(in)) {
        enter(GncState::kReturn, in, out);
        stepReturn(in, out);
        return;
    }
    const LawMode expected = m_state == GncState::kTrack ? LawMode::kTrack : LawMode::kAvoid;
    const bool law_ok = in.law.valid && in.law.mode == expected;
    // T_D: a manoeuvre is held this long before the next law output may replace it.
    if (law_ok && (!m_haveLatch || in.time_us - m_latchUs >= secondsToUs(m_p.t_d_s))) {
        m_latched = in.law.sp;
        m_latchUs = in.time_us;
        m_haveLatch = true;
    }
    stream(in, m_haveLatch ? m_latched : holdSetpoint(in), out);
}

bool ModeManager::passedNow(const ModeInput& in) const noexcept {
    return m_profile == Profile::kCorrected && !m_hasNet && m_p.passed_s > 0.0f &&
           in.law.valid && in.law.mode == LawMode::kAvoid && in.law.passed;
}

bool ModeManager::threatPassed(const ModeInput& in) noexcept {
    // A passed threat stays in the camera (the avoid law keeps it there), so it is seen long
    // after it stops mattering: waiting for t_R without a detection would hold the vehicle
    // off its mission while the threat recedes. The law must call it passed for passed_s
    // without a break, so one noisy velocity estimate does not end an escape.
    if (m_state != GncState::kAvoid || !passedNow(in)) {
        m_passing = false;
        return false;
    }
    if (!m_passing) {
        m_passing = true;
        m_passedSinceUs = in.time_us;
    }
    return in.time_us - m_passedSinceUs >= secondsToUs(m_p.passed_s);
}

void ModeManager::stepReturn(const ModeInput& in, ModeOutput& out) noexcept {
    if (in.ap.main_mode != px4::kMainOffboard && m_seenOffboard) {
        const Px4Mode wanted = px4ModeOf(m_wanted);
        const bool ours = in.ap.main_mode == wanted.main_mode && in.ap.sub_mode == wanted.sub_mode;
        if (!ours) {
            emit(out, EventKind::kExternalModeChange, Severity::kWarning, in.ap.main_mode);
            lockOut(in);
        }
        m_pending = ModeRequest::kNone;  // the ack, if it still comes, changes nothing
        lockOut(in);  // ours or not, this encounter is over
        enter(GncState::kMission, in, out);
        return;
    }
    if (in.ap.main_mode == px4::kMainOffboard) m_seenOffboard = true;
    // Still in OFFBOARD: back to work without another preroll, unless the threat has passed.
    if (in.target_confirmed && in.target_fresh && m_pending == ModeRequest::kNone &&
        !passedNow(in)) {
        enter(lawState(), in, out);
        stream(in, holdSetpoint(in), out);
        return;
    }
    Setpoint hover;
    hover.yaw_rad = in.ap.heading_rad;
    stream(in, hover, out);  // keep the proof of life until PX4 has switched
    if (m_pending == ModeRequest::kNone && in.time_us >= m_retryAtUs) request(m_wanted, out);
}

}  // namespace guidance
