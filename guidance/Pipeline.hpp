// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "common/Span.hpp"
#include "guidance/CameraModel.hpp"
#include "guidance/GuidanceLaw.hpp"
#include "guidance/ModeManager.hpp"
#include "guidance/Params.hpp"
#include "guidance/TargetPositioning.hpp"
#include "guidance/Tracker.hpp"

namespace guidance {

// When and where a processed frame was seen: the capture time of its image (the module's
// clock; 0 when the source cannot say, and then trk_latency_s before rx_us, or before now
// when rx_us is 0 too), and the part of the frame the detector ran on.
struct FrameInfo {
    uint64_t capture_us = 0;
    uint64_t rx_us = 0;
    ViewWindow view;
};

// Positioning -> tracker -> law -> mode manager for the chosen profile: the one object the
// firmware's guidance task owns. Boxes come in per processed frame, setpoints and mode
// requests go out per guidance tick. Params must have passed validate().
class Pipeline {
public:
    explicit Pipeline(const Params& p) noexcept;

    // One processed frame: every detector box and the vehicle state now. The boxes are placed
    // with the vehicle's state at the capture time, from a short history.
    void onFrame(const VehicleState& veh_now, common::Span<const BoxDetection> boxes,
                 const FrameInfo& info = FrameInfo{}) noexcept;

    // Where the detector should look next (its full-resolution window): the primary target, or
    // before one is confirmed the newest tentative track the detector saw in the last 0.3 s,
    // predicted into the image at veh's time; with no such track, the best lead of the last
    // 0.3 s (a box below the horizon scored over conf_look but not over conf_gnd), where it was
    // in the image; invalid when there is none in view.
    struct LookPoint {
        bool valid = false;
        float u = 0.0f;     // frame fractions, x right, y down
        float v = 0.0f;
        float side = 0.0f;  // expected box width, fraction of the frame width
    };
    LookPoint lookPoint(const VehicleState& veh) const noexcept;
    bool windowsEnabled() const noexcept { return m_windows >= 1; }
    bool searchWindowsEnabled() const noexcept { return m_windows >= 2; }
    float windowZoom() const noexcept { return m_windowZoom; }

    // One guidance tick: what the autopilot shows, the vehicle state now, and the ack of the
    // outstanding mode request if one arrived since the last tick.
    ModeOutput onTick(const AutopilotState& ap, const VehicleState& veh,
                      CommandResult result) noexcept;

    void setNet(bool has_net) noexcept { m_modes.setNet(has_net); }

    const Tracker& tracker() const noexcept { return m_tracker; }
    const ModeManager& modes() const noexcept { return m_modes; }
    const LawOutput& lastLaw() const noexcept { return m_law; }
    const TargetState& lastTarget() const noexcept { return m_target; }
    uint32_t framesSeen() const noexcept { return m_frames; }
    uint32_t leads() const noexcept { return m_leads; }
    // The confidence thresholds of positioning and of the leads (stable addresses: the detector
    // follows them).
    const float& confidenceMin() const noexcept { return m_positioning.confidence_min; }
    const float& confidenceLook() const noexcept { return m_positioning.confidence_look; }
    const float& confidenceGround() const noexcept { return m_positioning.confidence_ground; }
    // Frames taken before the oldest remembered state (placed with that one), or stamped
    // after now (a clock fault: placed with the state now).
    uint32_t framesOlderThanHistory() const noexcept { return m_framesTooOld; }
    uint32_t framesFromTheFuture() const noexcept { return m_framesFuture; }

private:
    // Vehicle states kept for latency compensation: one per tick and frame, so at 20 Hz
    // guidance and up to 30 Hz frames at least 0.3 s, past the Pi's inference latency.
    static constexpr size_t kHistory = 16;
    // A tentative track, or a lead, steers the window this long after it was last seen.
    static constexpr uint64_t kLookSeenUs = 300000;
    uint64_t frameTime(const FrameInfo& info, uint64_t now_us) noexcept;
    void remember(const VehicleState& veh) noexcept;
    VehicleState stateAt(uint64_t time_us, const VehicleState& now) const noexcept;
    float turnRateAt(uint64_t time_us, const VehicleState& now) const noexcept;
    // A box positioning refused for its score alone may still lead the next window.
    void considerLead(const BoxDetection& b, bool below_horizon, uint64_t now_us) noexcept;
    bool belowHorizon(const BoxDetection& b, const VehicleState& veh) const noexcept;

    Profile m_profile;
    uint8_t m_windows;  // DET_WINDOWS
    float m_windowZoom;  // DET_WIN_ZOOM
    uint64_t m_latency_us;
    float m_timeSigma_s;
    VehicleState m_history[kHistory];
    size_t m_historyCount = 0;
    size_t m_historyNext = 0;
    PositioningParams m_positioning;
    PositioningParams m_groundPositioning;  // the same, tracking over conf_gnd (below the horizon)
    LawParams m_lawParams;
    SpeedBudget m_budget;  // the speed limit and the vehicle's climb and descent
    CameraParams m_cameraParams;
    CameraModel m_camera;
    Tracker m_tracker;
    ModeManager m_modes;
    LawOutput m_law;
    AvoidMemory m_avoid;
    Vec3f m_resume_ned_mps = Vec3f::Zero();  // the velocity the vehicle resumes when handed back
    TargetState m_target;
    uint16_t m_lastFreshId = 0;
    bool m_freshSinceTick = false;
    uint64_t m_lastBoxUs = 0;  // when a frame last held a box positioning accepted
    bool m_anyBox = false;
    uint32_t m_frames = 0;
    // The lead: where a weak box was (centre and width, frame fractions), its score, when it
    // was seen.
    struct Lead {
        uint64_t seen_us = 0;
        float score = 0.0f;
        LookPoint look;
    };
    Lead m_lead;
    uint32_t m_leads = 0;  // boxes taken as the lead
    uint32_t m_framesTooOld = 0;
    uint32_t m_framesFuture = 0;
};

}  // namespace guidance
