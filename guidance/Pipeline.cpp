// SPDX-License-Identifier: MIT
#include "guidance/Pipeline.hpp"

namespace guidance {

Pipeline::Pipeline(const Params& p) noexcept
    : m_profile(p.profile),
      m_positioning(p.positioning),
      m_lawParams(p.law),
      m_speedMax_mps(p.limits.speed_max_mps),
      m_cameraParams(p.camera),
      m_camera(p.camera),
      m_tracker(p.tracker, p.camera, p.t_r_s),
      m_modes(p) {}

void Pipeline::onFrame(const VehicleState& veh, common::Span<const BoxDetection> boxes) noexcept {
    CameraMeasurement meas[kMaxMeasurementsPerScan];
    size_t n = 0;
    for (const BoxDetection& b : boxes) {
        if (n == kMaxMeasurementsPerScan) break;
        const CameraMeasurement m = m_profile == Profile::kPaper
                                        ? positionPaper(b, m_cameraParams, m_positioning)
                                        : positionCorrected(b, m_camera, m_positioning);
        if (m.valid) meas[n++] = m;
    }
    m_tracker.step(veh, common::Span<const CameraMeasurement>(meas, n));
    ++m_frames;
    const TargetState t = m_tracker.primary(veh);
    if (t.valid && t.fresh) {
        m_freshSinceTick = true;
        m_lastFreshId = t.id;
    }
}

ModeOutput Pipeline::onTick(const AutopilotState& ap, const VehicleState& veh,
                            CommandResult result) noexcept {
    m_target = m_tracker.primary(veh);
    const bool has_net = m_modes.hasNet();
    const float heading_rad = headingOf(veh.q_body_to_ned);
    if (m_profile == Profile::kPaper) {
        // Algorithm 2 acts on the detection itself (the latest box of the target).
        m_law = m_target.valid
                    ? paperLaw(m_target.last_meas, radToDeg(heading_rad), has_net, m_lawParams)
                    : LawOutput{};
    } else {
        m_law = correctedLaw(m_target, veh.v_ned_mps, heading_rad, has_net, m_lawParams,
                             m_speedMax_mps);
    }
    ModeInput in;
    in.time_us = veh.time_us;
    in.ap = ap;
    in.target_confirmed = m_target.valid;
    in.target_fresh = m_target.valid && m_freshSinceTick && m_target.id == m_lastFreshId;
    in.law = m_law;
    in.cmd_result = result;
    m_freshSinceTick = false;
    return m_modes.step(in);
}

}  // namespace guidance
