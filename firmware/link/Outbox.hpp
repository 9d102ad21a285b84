// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/SerialPort.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/services/CommandClient.hpp"

namespace fw {

// Every frame kestrel sends waits here until the serial port takes it. A frame is queued whole
// or not at all (a full queue drops and counts it), so the autopilot never sees half a frame
// from us; drain() writes as much as the port accepts and keeps the rest for the next cycle.
class Outbox final : public mavlink_gen::services::CommandTransport {
public:
    static constexpr size_t kCapacityBytes = 4096;

    Outbox(uint8_t sysid, uint8_t compid) noexcept : m_framer(sysid, compid) {}

    template <typename M>
    bool post(const M& msg) noexcept {
        uint8_t frame[mavlink_gen::kMaxFrameLen];
        const size_t n = m_framer.write(common::ByteSpan(frame, sizeof frame), msg);
        return append(frame, n);
    }
    void sendCommand(const mavlink_gen::CommandLong& cmd) noexcept override { (void)post(cmd); }

    // kOk (maybe partially drained), or the port's error (counted; bytes stay queued).
    common::Status drain(hal::SerialPort& port) noexcept;

    size_t queuedBytes() const noexcept { return m_len; }
    size_t highWater() const noexcept { return m_highWater; }
    uint32_t framesPosted() const noexcept { return m_posted; }
    uint32_t framesDropped() const noexcept { return m_dropped; }
    uint32_t writeErrors() const noexcept { return m_writeErrors; }
    uint64_t bytesWritten() const noexcept { return m_written; }

private:
    bool append(const uint8_t* frame, size_t n) noexcept;

    mavlink_gen::Framer m_framer;
    uint8_t m_buf[kCapacityBytes]{};
    size_t m_len = 0;
    size_t m_highWater = 0;
    uint32_t m_posted = 0;
    uint32_t m_dropped = 0;
    uint32_t m_writeErrors = 0;
    uint64_t m_written = 0;
};

}  // namespace fw
