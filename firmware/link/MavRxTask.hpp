// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/Runnable.hpp"
#include "hal/Clock.hpp"
#include "firmware/link/LinkSet.hpp"
#include "hal/SerialPort.hpp"
#include "mavlink_gen/Parser.hpp"
#include "mavlink_gen/Signing.hpp"
#include "mavlink_gen/services/AutopilotTracker.hpp"
#include "mavlink_gen/services/CommandClient.hpp"
#include "mavlink_gen/services/ParamServer.hpp"
#include "mavlink_gen/services/VehicleState.hpp"

namespace fw {

// The services every received frame is offered to.
struct RxServices {
    mavlink_gen::services::AutopilotTracker& autopilot;
    mavlink_gen::services::VehicleState& vehicle;
    mavlink_gen::services::CommandClient& commands;
    mavlink_gen::services::ParamServer& params;
    mavlink_gen::services::ParamTransport& param_tx;
};

// Every minor frame: drain every link's port into the router, which forwards frames between
// the autopilot and the ground station and hands kestrel's (and broadcasts) to the link
// services here. A port error is counted and reported once per outage of that port.
class MavRxTask final : public Runnable, public mavlink_gen::FrameSink {
public:
    static constexpr size_t kChunkBytes = 2048;  // ~22 ms of 921600 baud per read

    // With a verifier, frames for kestrel must pass it (bad signatures, replays and, when
    // required, unsigned frames are dropped and counted by the verifier).
    MavRxTask(hal::Clock& clock, LinkSet& links, const RxServices& services,
              mavlink_gen::Verifier* verifier = nullptr, int64_t unix_minus_monotonic_us = 0) noexcept
        : m_clock(clock), m_links(links), m_services(services), m_verifier(verifier), m_unixOffset_us(unix_minus_monotonic_us) {}
    void run(const Tick& tick) noexcept override;
    // Frames the router delivers to kestrel.
    void onFrame(const mavlink_gen::FrameView& f) noexcept override;

    // The autopilot link's parser (its counters: frames, CRC errors, gaps).
    const mavlink_gen::Parser& parser() const noexcept {
        return m_links.router().parser(m_links.routerLink(LinkSet::kAutopilot));
    }
    uint64_t bytesIn() const noexcept { return m_bytesIn; }
    uint64_t readErrors() const noexcept { return m_readErrors; }
    uint64_t framesHandled() const noexcept { return m_handled; }
    uint64_t framesRefused() const noexcept { return m_refused; }

private:
    void readLink(size_t i) noexcept;

    hal::Clock& m_clock;
    LinkSet& m_links;
    RxServices m_services;
    mavlink_gen::Verifier* m_verifier;
    int64_t m_unixOffset_us;
    uint64_t m_refused = 0;
    uint8_t m_chunk[kChunkBytes]{};
    uint64_t m_now_us = 0;
    uint64_t m_bytesIn = 0;
    uint64_t m_readErrors = 0;
    uint64_t m_handled = 0;
    bool m_inOutage[LinkSet::kMaxByteLinks] = {};
};

}  // namespace fw
