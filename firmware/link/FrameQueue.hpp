// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/SerialPort.hpp"
#include "mavlink_gen/services/Router.hpp"

namespace fw {

// Frames waiting for a port. A frame is queued whole or not at all (a full queue refuses and
// counts it), so the far end never sees half a frame from us; drain() writes as much as the port
// accepts and keeps the rest, in order, for the next cycle. The router writes into it as a link.
class FrameQueue final : public mavlink_gen::services::LinkOutput {
public:
    static constexpr size_t kCapacityBytes = 4096;

    bool write(common::ConstByteSpan frame) noexcept override;
    // kOk (maybe partially drained), or the port's error (counted; bytes stay queued).
    common::Status drain(hal::SerialPort& port) noexcept;

    size_t queuedBytes() const noexcept { return m_len; }
    size_t highWater() const noexcept { return m_highWater; }
    uint32_t framesQueued() const noexcept { return m_queued; }
    uint32_t framesDropped() const noexcept { return m_dropped; }
    uint32_t writeErrors() const noexcept { return m_writeErrors; }
    uint64_t bytesWritten() const noexcept { return m_written; }

private:
    uint8_t m_buf[kCapacityBytes]{};
    size_t m_len = 0;
    size_t m_highWater = 0;
    uint32_t m_queued = 0;
    uint32_t m_dropped = 0;
    uint32_t m_writeErrors = 0;
    uint64_t m_written = 0;
};

}  // namespace fw
