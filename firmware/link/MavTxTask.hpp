// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/Runnable.hpp"
#include "firmware/link/Outbox.hpp"
#include "hal/Clock.hpp"
#include "hal/SerialPort.hpp"
#include "mavlink_gen/services/CommandClient.hpp"

namespace fw {

// Every minor frame: command retries and timeouts, then the outbox onto the port.
class MavTxTask final : public Runnable {
public:
    MavTxTask(hal::Clock& clock, hal::SerialPort& port, Outbox& outbox,
              mavlink_gen::services::CommandClient& commands) noexcept
        : m_clock(clock), m_port(port), m_outbox(outbox), m_commands(commands) {}
    void run(const Tick&) noexcept override {
        m_commands.update(m_clock.nowUs(), m_outbox);
        (void)m_outbox.drain(m_port);
    }

private:
    hal::Clock& m_clock;
    hal::SerialPort& m_port;
    Outbox& m_outbox;
    mavlink_gen::services::CommandClient& m_commands;
};

// 1 Hz: kestrel's own HEARTBEAT (MAV_TYPE_ONBOARD_CONTROLLER, component 191), so PX4 and a
// ground station see the module; ACTIVE while the autopilot link is up, else STANDBY.
class HeartbeatTask final : public Runnable {
public:
    HeartbeatTask(Outbox& outbox, const bool& link_ok) noexcept : m_outbox(outbox), m_linkOk(link_ok) {}
    void run(const Tick&) noexcept override;
    uint32_t sent() const noexcept { return m_sent; }

private:
    Outbox& m_outbox;
    const bool& m_linkOk;
    uint32_t m_sent = 0;
};

}  // namespace fw
