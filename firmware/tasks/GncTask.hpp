// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/Runnable.hpp"
#include "firmware/detect/Detections.hpp"
#include "firmware/detect/WindowSchedule.hpp"
#include "firmware/link/Outbox.hpp"
#include "guidance/Pipeline.hpp"
#include "hal/Clock.hpp"
#include "mavlink_gen/services/AutopilotTracker.hpp"
#include "mavlink_gen/services/CommandClient.hpp"
#include "mavlink_gen/services/ParamServer.hpp"
#include "mavlink_gen/services/VehicleState.hpp"

namespace fw {

// The guidance task (20 Hz): feeds new detections and the vehicle's state to the guidance
// pipeline and turns what it decides into MAVLink — velocity setpoints, DO_SET_MODE requests
// through the command client, STATUSTEXT for its events — and feeds back the mode acks.
class GncTask final : public Runnable {
public:
    struct Links {
        const mavlink_gen::services::AutopilotTracker& autopilot;
        const mavlink_gen::services::VehicleState& vehicle;
        mavlink_gen::services::CommandClient& commands;
        Outbox& outbox;
        DetectionBuffer& detections;
        WindowHint& window;  // where the detector should look next, written every tick
        const guidance::Params& params;         // the live values the parameter server edits
        const mavlink_gen::services::ParamServer& param_server;  // changeCount() counts accepted sets
    };

    GncTask(hal::Clock& clock, const guidance::Params& params, const Links& links) noexcept
        : m_clock(clock), m_pipeline(params), m_links(links) {}
    void run(const Tick& tick) noexcept override;

    void setNet(bool has_net) noexcept { m_pipeline.setNet(has_net); }
    uint32_t paramsApplied() const noexcept { return m_applied; }
    const guidance::Pipeline& pipeline() const noexcept { return m_pipeline; }
    uint32_t setpointsSent() const noexcept { return m_setpoints; }
    uint32_t modeRequests() const noexcept { return m_requests; }
    uint32_t modeRequestsRefused() const noexcept { return m_requestsRefused; }
    // Largest speed any streamed setpoint asked for (metrics and the limits' proof).
    float maxCommandedSpeedMps() const noexcept { return m_maxSpeed_mps; }

private:
    guidance::VehicleState vehicleNow(uint64_t now_us) const noexcept;
    guidance::AutopilotState autopilotNow(const guidance::VehicleState& veh) const noexcept;
    guidance::CommandResult takeModeResult() noexcept;
    void emitEvents(const guidance::ModeOutput& out) noexcept;
    void applyParams() noexcept;

    hal::Clock& m_clock;
    guidance::Pipeline m_pipeline;
    Links m_links;
    DetectionFrame m_frame;
    uint32_t m_setpoints = 0;
    uint32_t m_requests = 0;
    uint32_t m_requestsRefused = 0;
    float m_maxSpeed_mps = 0.0f;
    uint32_t m_seenChanges = 0;
    uint32_t m_applied = 0;
    bool m_deferNoted = false;
};

}  // namespace fw
