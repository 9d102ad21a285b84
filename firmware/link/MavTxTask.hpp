// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/Runnable.hpp"
#include "firmware/link/LinkSet.hpp"
#include "firmware/link/Outbox.hpp"
#include "hal/Clock.hpp"
#include "hal/SerialPort.hpp"
#include "mavlink_gen/Signing.hpp"
#include "mavlink_gen/services/CommandClient.hpp"
#include "mavlink_gen/services/ParamServer.hpp"
#include "mavlink_gen/services/StatusText.hpp"

namespace fw {

// Every minor frame: command retries and timeouts, the parameter stream, queued STATUSTEXT
// chunks, then the outbox onto the port.
class MavTxTask final : public Runnable {
public:
    struct Services {
        mavlink_gen::services::CommandClient& commands;
        mavlink_gen::services::ParamServer& params;
        mavlink_gen::services::ParamTransport& param_tx;
        mavlink_gen::services::StatusTextQueue& texts;
    };
    MavTxTask(hal::Clock& clock, LinkSet& links, Outbox& outbox, const Services& services,
              mavlink_gen::Signer* signer = nullptr, int64_t unix_minus_monotonic_us = 0) noexcept
        : m_clock(clock), m_links(links), m_outbox(outbox), m_services(services), m_signer(signer),
          m_unixOffset_us(unix_minus_monotonic_us) {}
    void run(const Tick&) noexcept override {
        const uint64_t now = m_clock.nowUs();
        if (m_signer != nullptr) {
            // Frames are signed as they are posted during the next cycle; stamps stay increasing.
            const int64_t unix_us = static_cast<int64_t>(now) + m_unixOffset_us;
            m_signer->setTime(mavlink_gen::signingTimestampFromUnixUs(unix_us > 0 ? static_cast<uint64_t>(unix_us) : 0));
        }
        m_services.commands.update(now, m_outbox);
        m_services.params.update(now, m_services.param_tx);
        mavlink_gen::Statustext st;
        while (m_outbox.queuedBytes() < Outbox::kCapacityBytes / 2 && m_services.texts.pop(st)) (void)m_outbox.post(st);
        // kestrel's frames into the router (which queues them for the links they are for), then
        // every link's queue onto its port.
        m_links.localPort().setTime(now);
        (void)m_outbox.drain(m_links.localPort());
        for (size_t i = 0; i < m_links.byteLinks(); ++i) (void)m_links.txQueue(i).drain(m_links.port(i));
    }

private:
    hal::Clock& m_clock;
    LinkSet& m_links;
    Outbox& m_outbox;
    Services m_services;
    mavlink_gen::Signer* m_signer;
    int64_t m_unixOffset_us;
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
