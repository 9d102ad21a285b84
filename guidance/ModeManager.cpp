// SPDX-License-Identifier: MIT
#include "guidance/ModeManager.hpp"

namespace guidance {
namespace {

uint64_t secondsToUs(float s) noexcept { return static_cast<uint64_t>(s * 1e6f + 0.5f); }

bool isFailure(CommandResult r) noexcept {
    return r == CommandResult::kTemporarilyRejected || r == CommandResult::kDenied ||
           r == CommandResult::kTimeout;
}

}  // namespace

ModeManager::ModeManager(const Params& p) noexcept
    : m_profile(p.profile), m_p(p.mode), m_tR_s(p.t_r_s), m_limits(p.limits), m_hasNet(p.has_net) {
    m_backoff_s = m_p.retry_initial_s;
}

void ModeManager::setNet(bool has_net) noexcept {
    if (m_hasNet && !has_net) m_netReleased = true;
    m_hasNet = has_net;
}

uint32_t ModeManager::transitions(GncState from, GncState to) const noexcept {
    return m_counts[static_cast<size_t>(from)][static_cast<size_t>(to)];
}

Event* ModeManager::emit(ModeOutput& out, EventKind kind, Severity sev, uint32_t value) noexcept {
    if (out.event_count >= kMaxEventsPerStep) {
        ++m_droppedEvents;
        return nullptr;
    }
    Event& e = out.events[out.event_count++];
    e.kind = kind;
    e.severity = sev;
    e.from = m_state;
    e.to = m_state;
    e.value = value;
    return &e;
}

void ModeManager::enter(GncState to, const ModeInput& in, ModeOutput& out) noexcept {
    const GncState from = m_state;
    if (from == to) return;
    const uint32_t sent_before = m_sentInState;
    ++m_counts[static_cast<size_t>(from)][static_cast<size_t>(to)];
    ++m_transitionTotal;
    const bool commanding = to == GncState::kAvoid || to == GncState::kTrack;
    const Severity sev = to == GncState::kFailsafe ? Severity::kWarning
                         : commanding              ? Severity::kNotice
                                                   : Severity::kInfo;
    Event* e = emit(out, EventKind::kTransition, sev, 0);
    if (e != nullptr) e->to = to;
    m_state = to;
    m_enteredUs = in.time_us;
    m_sentInState = 0;
    switch (to) {
        case GncState::kFailsafe:
            m_pending = ModeRequest::kNone;
            m_streaming = false;
            m_haveLatch = false;
            break;
        case GncState::kMission:
            m_streaming = false;
            m_warm = false;
            m_haveLatch = false;
            break;
        case GncState::kPreroll:
            if (m_warm) {
                // The stream PX4 needs has already run while the target was being confirmed:
                // PREROLL counts it, so its time and setpoints are not paid twice.
                m_enteredUs = m_warmSinceUs;
                m_sentInState = sent_before;
                m_warm = false;
            } else {
                startStream(in);
            }
            m_backoff_s = m_p.retry_initial_s;
            m_retryAtUs = 0;
            m_retries = 0;
            m_seenOffboard = false;
            break;
        case GncState::kAvoid:
        case GncState::kTrack:
            m_haveLatch = false;
            m_passing = false;
            break;
        case GncState::kReturn:
            m_wanted = ModeRequest::kMission;
            m_retryAtUs = in.time_us;
            m_backoff_s = m_p.retry_initial_s;
            break;
    }
}

void ModeManager::lockOut(const ModeInput& in) noexcept {
    // No new engagement for this target until it is lost: a passed threat seen again over the
    // shoulder, or a returned-from target, would otherwise re-enter Offboard for the same
    // encounter (mode chatter).
    m_lockout = true;
    m_lockoutId = in.target_id;
    m_afterEncounter = true;
}

void ModeManager::request(ModeRequest r, ModeOutput& out) noexcept {
    m_pending = r;
    out.request = r;
    out.request_mode = px4ModeOf(r);
}

void ModeManager::refused(const ModeInput& in, ModeOutput& out, EventKind kind) noexcept {
    // Back off exponentially: PX4 refuses OFFBOARD until it has seen the stream, and a tight
    // retry loop would flood the link for nothing.
    const uint32_t backoff_ms = static_cast<uint32_t>(m_backoff_s * 1000.0f + 0.5f);
    emit(out, kind, Severity::kWarning, backoff_ms);
    m_retryAtUs = in.time_us + secondsToUs(m_backoff_s);
    m_backoff_s = m_backoff_s * 2.0f > m_p.retry_max_s ? m_p.retry_max_s : m_backoff_s * 2.0f;
    ++m_retries;
}

void ModeManager::handleResult(const ModeInput& in, ModeOutput& out) noexcept {
    if (in.cmd_result == CommandResult::kNone || m_pending == ModeRequest::kNone) return;
    const ModeRequest kind = m_pending;
    m_pending = ModeRequest::kNone;
    const bool timeout = in.cmd_result == CommandResult::kTimeout;
    if (kind == ModeRequest::kOffboard) {
        if (in.cmd_result == CommandResult::kAccepted) {
            m_offboardSinceUs = in.time_us;
            // Accepted after we gave up (target lost in PREROLL): leave OFFBOARD cleanly.
            enter(m_state == GncState::kPreroll ? lawState() : GncState::kReturn, in, out);
        } else if (isFailure(in.cmd_result) && m_state == GncState::kPreroll) {
            refused(in, out, timeout ? EventKind::kCommandTimeout : EventKind::kOffboardRefused);
        }
        return;
    }
    if (in.cmd_result == CommandResult::kAccepted) {
        if (m_state == GncState::kReturn) lockOut(in);  // this encounter is over
        enter(GncState::kMission, in, out);
        return;
    }
    if (!isFailure(in.cmd_result) || m_state != GncState::kReturn) return;
    if (kind == ModeRequest::kMission) {
        // No mission to go back to (DENIED) or not now: hold position instead.
        emit(out, EventKind::kMissionRefused, Severity::kWarning, 0);
        m_wanted = ModeRequest::kHold;
        m_retryAtUs = in.time_us;
    } else {
        refused(in, out, timeout ? EventKind::kCommandTimeout : EventKind::kHoldRefused);
    }
}

Setpoint ModeManager::holdSetpoint(const ModeInput& in) const noexcept {
    Setpoint sp;
    sp.yaw_rad = in.ap.heading_rad;
    // The paper starts Offboard with set_velocity_ned(0, 0, 0); corrected holds the velocity
    // the vehicle flies, so engaging does not brake it in front of a threat.
    sp.v_ned_mps = m_profile == Profile::kPaper ? Vec3f::Zero() : in.ap.v_ned_mps;
    return sp;
}

void ModeManager::startStream(const ModeInput& in) noexcept {
    m_streaming = false;
    m_limits.reset(in.ap.v_ned_mps);  // the stream starts from what the vehicle flies
}

void ModeManager::stream(const ModeInput& in, const Setpoint& sp, ModeOutput& out) noexcept {
    const uint64_t period_us = secondsToUs(1.0f / m_p.stream_rate_hz);
    if (!m_streaming) {
        m_streaming = true;
        m_nextSendUs = in.time_us;
        m_lastSendUs = in.time_us - period_us;
    }
    if (in.time_us < m_nextSendUs) return;
    const float dt_s = static_cast<float>(in.time_us - m_lastSendUs) * 1e-6f;
    Setpoint want = sp;
    if (m_profile == Profile::kCorrected && m_state == GncState::kTrack &&
        m_p.track_accel_mps2 > 0.0f) {
        // Gentle by design, not a clamp: nothing is flagged or reported. Only the horizontal
        // part tilts the vehicle, and its camera with it; the vertical part is thrust alone and
        // moves at the safety limit's rate. Ramped with the rest, a vertical correction had to
        // share 2 m/s^2 with the braking near the net: the vehicle still climbed 0.6 m past a
        // climbing target when it reached it (track_climb, seeds 1 and 5, the real detector).
        const Vec3f& last = m_limits.last();
        const Vec2f h = stepToward(Vec2f(last.head<2>()), Vec2f(sp.v_ned_mps.head<2>()),
                                   m_p.track_accel_mps2 * dt_s);
        want.v_ned_mps = Vec3f(h.x(), h.y(), sp.v_ned_mps.z());
    }
    uint8_t flags = 0;
    out.sp = m_limits.apply(want, in.ap.p_ned_m, dt_s, flags);
    out.stream = true;
    out.limit_flags = flags;
    const uint8_t rising = static_cast<uint8_t>(flags & ~m_prevLimitFlags);
    if (rising != 0) emit(out, EventKind::kLimitClamp, Severity::kNotice, flags);
    m_prevLimitFlags = flags;
    m_lastSendUs = in.time_us;
    ++m_sentInState;
    m_nextSendUs += period_us;
    if (m_nextSendUs <= in.time_us) m_nextSendUs = in.time_us + period_us;
}

bool ModeManager::externalChange(const ModeInput& in) const noexcept {
    if (in.ap.main_mode == px4::kMainOffboard) return false;
    // The heartbeat may still show the old mode just after the ack; give it mode_confirm_s.
    return m_seenOffboard || in.time_us - m_offboardSinceUs >= secondsToUs(m_p.mode_confirm_s);
}

}  // namespace guidance
