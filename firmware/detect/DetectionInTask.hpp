// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/Runnable.hpp"
#include "firmware/detect/DetectionDatagram.hpp"
#include "hal/Clock.hpp"
#include "hal/UdpSocket.hpp"

namespace fw {

// Takes detections from an external detector over UDP (the paper's link) and publishes each
// good datagram as the newest detection frame. Bad datagrams are counted and logged (throttled
// to the first of each outage), never half-used. Without a socket the task does nothing.
class DetectionInTask final : public Runnable {
public:
    static constexpr uint32_t kMaxDatagramsPerRun = 4;

    DetectionInTask(hal::Clock& clock, hal::UdpSocket* socket, DetectionBuffer& out) noexcept
        : m_clock(clock), m_socket(socket), m_out(out) {}
    void run(const Tick& tick) noexcept override;

    uint32_t accepted() const noexcept { return m_accepted; }
    uint32_t rejected() const noexcept { return m_rejected; }

private:
    hal::Clock& m_clock;
    hal::UdpSocket* m_socket;
    DetectionBuffer& m_out;
    uint8_t m_buf[1024]{};
    uint32_t m_accepted = 0;
    uint32_t m_rejected = 0;
    bool m_lastBad = false;
};

}  // namespace fw
