// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/link/FrameQueue.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/services/CommandClient.hpp"

namespace fw {

// Every frame kestrel itself sends: framed with its own identity and sequence numbers, queued
// whole (a full queue drops and counts the frame), and handed on by drain() — to the router,
// which forwards it to the links it is for, or straight to a port.
class Outbox final : public mavlink_gen::services::CommandTransport {
public:
    static constexpr size_t kCapacityBytes = FrameQueue::kCapacityBytes;

    // With a signer every frame is signed (the signer's clock is set by mav_tx each cycle).
    Outbox(uint8_t sysid, uint8_t compid, mavlink_gen::Signer* signer = nullptr) noexcept
        : m_framer(sysid, compid, signer) {}

    template <typename M>
    bool post(const M& msg) noexcept {
        uint8_t frame[mavlink_gen::kMaxFrameLen];
        const size_t n = m_framer.write(common::ByteSpan(frame, sizeof frame), msg);
        return m_queue.write(common::ConstByteSpan(frame, n));
    }
    void sendCommand(const mavlink_gen::CommandLong& cmd) noexcept override { (void)post(cmd); }
    common::Status drain(hal::SerialPort& port) noexcept { return m_queue.drain(port); }

    size_t queuedBytes() const noexcept { return m_queue.queuedBytes(); }
    size_t highWater() const noexcept { return m_queue.highWater(); }
    uint32_t framesPosted() const noexcept { return m_queue.framesQueued(); }
    uint32_t framesDropped() const noexcept { return m_queue.framesDropped(); }
    uint32_t writeErrors() const noexcept { return m_queue.writeErrors(); }
    uint64_t bytesWritten() const noexcept { return m_queue.bytesWritten(); }

private:
    mavlink_gen::Framer m_framer;
    FrameQueue m_queue;
};

}  // namespace fw
