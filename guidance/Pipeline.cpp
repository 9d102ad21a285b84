// SPDX-License-Identifier: MIT
#include "guidance/Pipeline.hpp"

namespace guidance {

Pipeline::Pipeline(const Params& p) noexcept
    : m_profile(p.profile),
      m_windows(p.detect_windows),
      m_windowZoom(p.detect_window_zoom),
      m_latency_us(static_cast<uint64_t>(p.tracker.latency_s * 1e6f)),
      m_timeSigma_s(p.tracker.time_sigma_s),
      m_positioning(p.positioning),
      m_groundPositioning(p.positioning),
      m_lawParams(p.law),
      m_budget(p.limits),
      m_cameraParams(p.camera),
      m_camera(p.camera),
      m_tracker(p.tracker, p.camera, p.t_r_s),
      m_modes(p) {
    // Below the horizon a box that passes conf_gnd may also start and confirm a track.
    m_groundPositioning.confidence_min = p.positioning.confidence_ground;
    m_groundPositioning.confidence_confirm = p.positioning.confidence_ground;
}

void Pipeline::remember(const VehicleState& veh) noexcept {
    if (m_historyCount > 0) {
        const size_t last = (m_historyNext + kHistory - 1u) % kHistory;
        if (veh.time_us <= m_history[last].time_us) return;
    }
    m_history[m_historyNext] = veh;
    m_historyNext = (m_historyNext + 1u) % kHistory;
    if (m_historyCount < kHistory) ++m_historyCount;
}

VehicleState Pipeline::stateAt(uint64_t time_us, const VehicleState& now) const noexcept {
    // Interpolate between the two remembered states around time_us (position, velocity
    // linearly, attitude by slerp); before the oldest, the oldest; after the newest, now.
    VehicleState after = now;
    for (size_t k = 0; k < m_historyCount; ++k) {
        const VehicleState& s = m_history[(m_historyNext + kHistory - 1u - k) % kHistory];
        if (s.time_us <= time_us) {
            if (after.time_us <= s.time_us) return s;
            const float a = static_cast<float>(time_us - s.time_us) /
                            static_cast<float>(after.time_us - s.time_us);
            VehicleState v;
            v.time_us = time_us;
            v.p_ned_m = s.p_ned_m + (after.p_ned_m - s.p_ned_m) * a;
            v.v_ned_mps = s.v_ned_mps + (after.v_ned_mps - s.v_ned_mps) * a;
            v.q_body_to_ned = s.q_body_to_ned.slerp(a, after.q_body_to_ned);
            return v;
        }
        after = s;
    }
    return after;
}

float Pipeline::turnRateAt(uint64_t time_us, const VehicleState& now) const noexcept {
    // Rotation over the 50 ms around the frame time (one guidance tick each side at most).
    constexpr uint64_t kHalfUs = 25000;
    const VehicleState a = stateAt(time_us > kHalfUs ? time_us - kHalfUs : 0u, now);
    const VehicleState b = stateAt(time_us + kHalfUs < now.time_us ? time_us + kHalfUs : now.time_us, now);
    if (b.time_us <= a.time_us) return 0.0f;
    const float dt_s = static_cast<float>(b.time_us - a.time_us) * 1e-6f;
    return a.q_body_to_ned.angularDistance(b.q_body_to_ned) / dt_s;
}

uint64_t Pipeline::frameTime(const FrameInfo& info, uint64_t now_us) noexcept {
    uint64_t capture_us = info.capture_us;
    if (capture_us == 0) {
        const uint64_t seen_us = info.rx_us != 0 && info.rx_us <= now_us ? info.rx_us : now_us;
        capture_us = seen_us > m_latency_us ? seen_us - m_latency_us : seen_us;
    }
    if (capture_us > now_us) {
        ++m_framesFuture;
        return now_us;
    }
    const size_t oldest = (m_historyNext + kHistory - m_historyCount) % kHistory;
    if (m_historyCount > 0 && capture_us < m_history[oldest].time_us) ++m_framesTooOld;
    return capture_us;
}

bool Pipeline::belowHorizon(const BoxDetection& b, const VehicleState& veh) const noexcept {
    const Vec2f c = m_camera.normalise(0.5f * (b.x_min + b.x_max) * m_camera.width(),
                                       0.5f * (b.y_min + b.y_max) * m_camera.height());
    return (m_tracker.cameraToNed(veh) * Vec3f(c.x(), c.y(), 1.0f)).z() > 0.0f;
}

void Pipeline::considerLead(const BoxDetection& b, bool below_horizon, uint64_t now_us) noexcept {
    // Below the horizon only. There a drone stands against the ground, where at half
    // resolution it scores low (docs/detector.md: at 8-20 m, one within 15 luma levels of its
    // surround is found in 39 % of frames) and a full-resolution look scores it high. Above
    // it, the weak boxes are mostly distant birds, specks on the sky that a full-resolution look
    // scores as drones: leads there took the vehicle over for birds in 16 of 20 birds_only runs.
    // Not over the threshold a box below the horizon is tracked over (the paper has just one).
    const float track_min = m_profile == Profile::kCorrected ? m_positioning.confidence_ground
                                                             : m_positioning.confidence_min;
    if (m_windows < 1 || !below_horizon || !(b.confidence > m_positioning.confidence_look) ||
        !(b.confidence <= track_min) || b.class_id >= kClassCount || !boxWellFormed(b)) {
        return;
    }
    const bool fresh = m_lead.seen_us != 0 && now_us <= m_lead.seen_us + kLookSeenUs;
    if (fresh && !(b.confidence > m_lead.score)) return;
    m_lead.seen_us = now_us;
    m_lead.score = b.confidence;
    m_lead.look.u = 0.5f * (b.x_min + b.x_max);
    m_lead.look.v = 0.5f * (b.y_min + b.y_max);
    m_lead.look.side = b.x_max - b.x_min;
    m_lead.look.valid = true;
    ++m_leads;
}

void Pipeline::onFrame(const VehicleState& veh_now, common::Span<const BoxDetection> boxes,
                       const FrameInfo& info) noexcept {
    // The boxes show the world as it was when the image was taken: place them from where the
    // vehicle was and how it was turned then (a 90 deg/s yaw is 4.5 deg of bearing in 50 ms).
    remember(veh_now);
    const uint64_t t_frame_us = frameTime(info, veh_now.time_us);
    const VehicleState veh = t_frame_us < veh_now.time_us ? stateAt(t_frame_us, veh_now) : veh_now;
    CameraMeasurement meas[kMaxMeasurementsPerScan];
    size_t n = 0;
    for (const BoxDetection& b : boxes) {
        if (n == kMaxMeasurementsPerScan) break;
        // The paper has one threshold; corrected, a box below the horizon has conf_gnd's, and
        // one above it must pass conf_confirm to start or confirm a track. The leads steer the
        // detector's windows, which both profiles share.
        const bool below = boxWellFormed(b) && belowHorizon(b, veh);
        const CameraMeasurement m =
            m_profile == Profile::kPaper
                ? positionPaper(b, m_cameraParams, m_positioning)
                : positionCorrected(b, m_camera, below ? m_groundPositioning : m_positioning);
        if (m.valid) {
            meas[n++] = m;
        } else {
            considerLead(b, below, veh_now.time_us);
        }
    }
    // A box placed with the attitude of a slightly wrong instant is off in bearing by the turn
    // in between: 1-2 degrees while the vehicle pitches into an escape, ten times the pixel
    // noise. Unmodelled, that error jerked the filter's vertical velocity by metres per second,
    // moved the track off the target's bearing and started duplicate tracks.
    const float turn_radps = m_timeSigma_s > 0.0f ? turnRateAt(veh.time_us, veh_now) : 0.0f;
    const float sigma_turn = turn_radps * m_timeSigma_s;
    for (size_t i = 0; i < n; ++i) {
        const float z = meas[i].p_cam_m.z();
        if (!meas[i].range_valid || !(z > 0.0f)) continue;
        meas[i].cov_cam_m2(0, 0) += z * z * sigma_turn * sigma_turn;
        meas[i].cov_cam_m2(1, 1) += z * z * sigma_turn * sigma_turn;
    }
    if (n > 0) {
        m_lastBoxUs = veh_now.time_us;
        m_anyBox = true;
    }
    m_tracker.step(veh, common::Span<const CameraMeasurement>(meas, n), info.view);
    ++m_frames;
    const TargetState t = m_tracker.primary(veh);
    if (t.valid && t.fresh) {
        m_freshSinceTick = true;
        m_lastFreshId = t.id;
    }
}

Pipeline::LookPoint Pipeline::lookPoint(const VehicleState& veh) const noexcept {
    const Track* pick = nullptr;
    const TargetState primary = m_tracker.primary(veh);
    for (size_t i = 0; i < kTrackCapacity; ++i) {
        const Track& t = m_tracker.track(i);
        if (t.status == TrackStatus::kFree) continue;
        if (primary.valid) {
            if (t.id == primary.id) pick = &t;  // coasting too: look where it should be
        } else if (veh.time_us <= t.last_update_us + kLookSeenUs &&
                   (pick == nullptr || t.last_update_us > pick->last_update_us)) {
            pick = &t;
        }
    }
    if (pick == nullptr && m_lead.seen_us != 0 && veh.time_us <= m_lead.seen_us + kLookSeenUs) {
        // Where the box was, not predicted: a lead has no velocity. A model-sized window keeps
        // it in view over the 0.3 s a lead lasts unless the vehicle turns hard.
        return m_lead.look;
    }
    LookPoint p;
    if (pick == nullptr || !m_tracker.imagePosition(*pick, veh, p.u, p.v)) return p;
    if (p.u < 0.0f || p.u > 1.0f || p.v < 0.0f || p.v > 1.0f) return p;
    const float range_m = (pick->x.head<3>() - veh.p_ned_m).norm();
    const uint8_t cls = pick->last_meas.class_id < kClassCount ? pick->last_meas.class_id : 1u;
    if (range_m > 0.1f) p.side = m_positioning.class_size[cls].width_m * m_camera.fx() / range_m / m_camera.width();
    p.valid = true;
    return p;
}

ModeOutput Pipeline::onTick(const AutopilotState& ap, const VehicleState& veh,
                            CommandResult result) noexcept {
    remember(veh);
    m_target = m_tracker.primary(veh);
    const bool has_net = m_modes.hasNet();
    const float heading_rad = headingOf(veh.q_body_to_ned);
    if (m_profile == Profile::kPaper) {
        // Algorithm 2 acts on the detection itself (the latest box of the target).
        m_law = m_target.valid
                    ? paperLaw(m_target.last_meas, radToDeg(heading_rad), has_net, m_lawParams)
                    : LawOutput{};
    } else {
        // What the vehicle flies while PX4 has it is what it flies again once handed back.
        const GncState s = m_modes.state();
        if (s == GncState::kMission || s == GncState::kPreroll || s == GncState::kFailsafe) {
            m_resume_ned_mps = veh.v_ned_mps;
        }
        m_law = correctedLaw(m_target, veh.v_ned_mps, heading_rad, has_net, m_lawParams,
                             m_budget, &m_avoid, &m_resume_ned_mps);
    }
    ModeInput in;
    in.time_us = veh.time_us;
    in.ap = ap;
    in.target_confirmed = m_target.valid;
    in.target_fresh = m_target.valid && m_freshSinceTick && m_target.id == m_lastFreshId;
    in.target_id = m_target.id;
    // A box lately, of a tentative track or of none yet (the tracker's confirmation is what
    // engages; this only starts the stream early). Half a second bridges the frames a distant
    // drone is missed in.
    constexpr uint64_t kRecentBoxUs = 500000;
    in.detection_recent = m_anyBox && veh.time_us <= m_lastBoxUs + kRecentBoxUs;
    in.law = m_law;
    in.cmd_result = result;
    m_freshSinceTick = false;
    return m_modes.step(in);
}

}  // namespace guidance
