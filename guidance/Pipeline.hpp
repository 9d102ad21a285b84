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

// Positioning -> tracker -> law -> mode manager for the chosen profile: the one object the
// firmware's guidance task owns. Boxes come in per processed frame, setpoints and mode
// requests go out per guidance tick. Params must have passed validate().
class Pipeline {
public:
    explicit Pipeline(const Params& p) noexcept;

    // One processed frame: every detector box, and the vehicle state at the frame's time.
    void onFrame(const VehicleState& veh, common::Span<const BoxDetection> boxes) noexcept;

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

private:
    static constexpr size_t kHistory = 8;  // vehicle states kept for latency compensation
    void remember(const VehicleState& veh) noexcept;
    VehicleState stateAt(uint64_t time_us, const VehicleState& now) const noexcept;
    float turnRateAt(uint64_t time_us, const VehicleState& now) const noexcept;

    Profile m_profile;
    uint64_t m_latency_us;
    float m_timeSigma_s;
    VehicleState m_history[kHistory];
    size_t m_historyCount = 0;
    size_t m_historyNext = 0;
    PositioningParams m_positioning;
    LawParams m_lawParams;
    float m_speedMax_mps;
    CameraParams m_cameraParams;
    CameraModel m_camera;
    Tracker m_tracker;
    ModeManager m_modes;
    LawOutput m_law;
    AvoidMemory m_avoid;
    TargetState m_target;
    uint16_t m_lastFreshId = 0;
    bool m_freshSinceTick = false;
    uint32_t m_frames = 0;
};

}  // namespace guidance
