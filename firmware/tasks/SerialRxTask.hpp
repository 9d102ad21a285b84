// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Ring.hpp"
#include "firmware/Runnable.hpp"
#include "firmware/config/AppCfg.hpp"
#include "hal/SerialPort.hpp"

namespace fw {

// Drains the autopilot serial port every minor frame into a fixed ring for the protocol
// layer. A read error is counted and reported once per outage; bytes that do not fit the ring
// are counted as overflow (the ring never overwrites bytes still unread).
class SerialRxTask final : public Runnable {
public:
    explicit SerialRxTask(hal::SerialPort& port) noexcept : m_port(port) {}
    void run(const Tick& tick) noexcept override;

    common::Ring<uint8_t, cfg::kRxRingBytes>& rx() noexcept { return m_rx; }
    const common::Ring<uint8_t, cfg::kRxRingBytes>& rx() const noexcept { return m_rx; }
    uint64_t bytesIn() const noexcept { return m_bytesIn; }
    uint64_t readErrors() const noexcept { return m_readErrors; }
    uint64_t overflowBytes() const noexcept { return m_overflow; }

private:
    hal::SerialPort& m_port;
    common::Ring<uint8_t, cfg::kRxRingBytes> m_rx;
    uint8_t m_chunk[cfg::kSerialReadChunkBytes]{};
    uint64_t m_bytesIn = 0;
    uint64_t m_readErrors = 0;
    uint64_t m_overflow = 0;
    bool m_inOutage = false;
};

}  // namespace fw
