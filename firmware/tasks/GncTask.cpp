// SPDX-License-Identifier: MIT
#include "firmware/tasks/GncTask.hpp"

#include "firmware/Log.hpp"
#include "guidance/Frames.hpp"
#include "mavlink_gen/services/Messages.hpp"

namespace fw {
namespace {
constexpr uint16_t kCmdDoSetMode = 176;
constexpr uint8_t kLandedOnGround = 1;
}  // namespace

guidance::VehicleState GncTask::vehicleNow(uint64_t now_us) const noexcept {
    guidance::VehicleState v;
    v.time_us = now_us;
    const auto& local = m_links.vehicle.local().value;
    const auto& att = m_links.vehicle.attitude().value;
    v.p_ned_m = guidance::Vec3f(local.x_m, local.y_m, local.z_m);
    v.v_ned_mps = guidance::Vec3f(local.vx_mps, local.vy_mps, local.vz_mps);
    v.q_body_to_ned = guidance::Quatf(guidance::rotationBodyToNed(att.roll_rad, att.pitch_rad, att.yaw_rad));
    return v;
}

guidance::AutopilotState GncTask::autopilotNow(const guidance::VehicleState& veh) const noexcept {
    const auto& hb = m_links.autopilot.status();
    const auto& ext = m_links.vehicle.extended();
    guidance::AutopilotState ap;
    // Without fresh position and attitude the laws would steer blind: treat that as a lost link.
    const uint64_t now = veh.time_us;
    const bool state_fresh = m_links.vehicle.local().ageUs(now) < 500000 && m_links.vehicle.attitude().ageUs(now) < 500000;
    ap.link_ok = hb.link_ok && state_fresh;
    ap.armed = hb.armed;
    ap.landed = !ext.valid || ext.value.landed_state == kLandedOnGround;
    ap.main_mode = hb.main_mode;
    ap.sub_mode = hb.sub_mode;
    ap.p_ned_m = veh.p_ned_m;
    ap.v_ned_mps = veh.v_ned_mps;
    ap.heading_rad = m_links.vehicle.attitude().value.yaw_rad;
    return ap;
}

guidance::CommandResult GncTask::takeModeResult() noexcept {
    mavlink_gen::services::CommandOutcome o;
    guidance::CommandResult r = guidance::CommandResult::kNone;
    while (m_links.commands.takeOutcome(o)) {
        if (o.command != kCmdDoSetMode) continue;
        if (o.timed_out) r = guidance::CommandResult::kTimeout;
        else if (o.result == 0) r = guidance::CommandResult::kAccepted;
        else if (o.result == 1) r = guidance::CommandResult::kTemporarilyRejected;
        else r = guidance::CommandResult::kDenied;  // DENIED, UNSUPPORTED, FAILED, …: not now
        if (r != guidance::CommandResult::kAccepted) ++m_requestsRefused;
    }
    return r;
}

void GncTask::emitEvents(const guidance::ModeOutput& out) noexcept {
    for (size_t i = 0; i < out.event_count; ++i) {
        char text[51] = {};
        guidance::formatEvent(out.events[i], text, sizeof text);
        (void)m_links.outbox.post(mavlink_gen::services::statusText(static_cast<uint8_t>(out.events[i].severity), text));
        logLine(static_cast<Severity>(out.events[i].severity), "gnc: %s", text);
    }
}

// A changed parameter set reaches the pipeline only while kestrel is not commanding: rebuilding
// the tracker and mode manager mid-manoeuvre would drop the target. The net state is the
// exception — releasing the net must turn tracking into avoidance at once.
void GncTask::applyParams() noexcept {
    const uint32_t changes = m_links.param_server.changeCount();
    if (changes == m_seenChanges) return;
    m_pipeline.setNet(m_links.params.has_net);
    const guidance::GncState s = m_pipeline.modes().state();
    if (s != guidance::GncState::kMission && s != guidance::GncState::kFailsafe) {
        if (!m_deferNoted) logLine(Severity::kNotice, "gnc: parameter change applies after this encounter");
        m_deferNoted = true;
        return;
    }
    const bool net = m_pipeline.modes().hasNet();
    m_pipeline = guidance::Pipeline(m_links.params);
    m_pipeline.setNet(net);
    m_seenChanges = changes;
    m_deferNoted = false;
    ++m_applied;
}

void GncTask::run(const Tick&) noexcept {
    applyParams();
    const uint64_t now = m_clock.nowUs();
    const guidance::VehicleState veh = vehicleNow(now);
    while (m_links.detections.take(m_frame)) {  // every frame since the last tick, in order
        m_pipeline.onFrame(veh, common::Span<const guidance::BoxDetection>(m_frame.boxes, m_frame.count),
                            guidance::FrameInfo{m_frame.capture_us, m_frame.rx_us, m_frame.view});
    }
    const guidance::Pipeline::LookPoint look = m_pipeline.lookPoint(veh);
    m_links.window = WindowHint{m_pipeline.windowsEnabled(), m_pipeline.searchWindowsEnabled(), look.valid, look.u,
                                look.v, look.side, now, m_pipeline.windowZoom()};
    const guidance::AutopilotState ap = autopilotNow(veh);
    const guidance::ModeOutput out = m_pipeline.onTick(ap, veh, takeModeResult());
    if (out.stream) {
        const auto& v = out.sp.v_ned_mps;
        (void)m_links.outbox.post(mavlink_gen::services::velocitySetpoint(static_cast<uint32_t>(now / 1000), v.x(), v.y(),
                                                                          v.z(), out.sp.yaw_rad, m_links.autopilot.sysid(),
                                                                          m_links.autopilot.compid()));
        ++m_setpoints;
        const float speed = v.norm();
        if (speed > m_maxSpeed_mps) m_maxSpeed_mps = speed;
    }
    if (out.request != guidance::ModeRequest::kNone) {
        const auto cmd = mavlink_gen::services::setModeCommand(m_links.autopilot.sysid(), m_links.autopilot.compid(),
                                                               ap.armed, out.request_mode.main_mode,
                                                               out.request_mode.sub_mode);
        if (m_links.commands.send(cmd, now, m_links.outbox) == common::Status::kOk) ++m_requests;
        else logLine(Severity::kWarning, "gnc: mode request dropped, one still outstanding");
    }
    emitEvents(out);
}

}  // namespace fw
