// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/Runnable.hpp"
#include "hal/Clock.hpp"
#include "hal/SerialPort.hpp"
#include "mavlink_gen/Parser.hpp"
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

// Every minor frame: drain the autopilot port into the MAVLink parser and hand each frame to
// the link services. A port error is counted and reported once per outage.
class MavRxTask final : public Runnable, private mavlink_gen::FrameSink {
public:
    static constexpr size_t kChunkBytes = 2048;  // ~22 ms of 921600 baud per read

    MavRxTask(hal::Clock& clock, hal::SerialPort& port, const RxServices& services) noexcept
        : m_clock(clock), m_port(port), m_services(services) {}
    void run(const Tick& tick) noexcept override;

    const mavlink_gen::Parser& parser() const noexcept { return m_parser; }
    uint64_t bytesIn() const noexcept { return m_bytesIn; }
    uint64_t readErrors() const noexcept { return m_readErrors; }
    uint64_t framesHandled() const noexcept { return m_handled; }

private:
    void onFrame(const mavlink_gen::FrameView& f) noexcept override;

    hal::Clock& m_clock;
    hal::SerialPort& m_port;
    RxServices m_services;
    mavlink_gen::Parser m_parser;
    uint8_t m_chunk[kChunkBytes]{};
    uint64_t m_now_us = 0;
    uint64_t m_bytesIn = 0;
    uint64_t m_readErrors = 0;
    uint64_t m_handled = 0;
    bool m_inOutage = false;
};

}  // namespace fw
