// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Span.hpp"
#include "common/Status.hpp"
#include "hal/Frame.hpp"
#include "hal/sim/Image.hpp"

namespace hal::sim {

// The simulator's camera frames as a latest-value ring in one block of memory: a small file
// header, then slot_count slots, each a slot header and the pixels. The same bytes serve in
// process (a plain buffer) and between processes (a shared file mapping, RingFile.hpp); the
// layout is docs/icd-sim-camera.md. One writer; any number of readers, who never write.
// Each slot is a sequence lock: odd while the writer fills it, so a reader that raced the
// writer sees the lock change and drops the copy instead of handing out a torn frame.
namespace ring {
constexpr uint32_t kMagic = 0x4D41434Bu;  // "KCAM" in memory order on a little-endian host
constexpr uint32_t kVersion = 1;
constexpr uint32_t kFileHeaderBytes = 64;
constexpr uint32_t kSlotHeaderBytes = 64;
constexpr uint32_t kStateLive = 1;
constexpr uint32_t kStateClosed = 2;
// File header offsets (u32 unless noted).
constexpr size_t kOffMagic = 0, kOffVersion = 4, kOffHeaderBytes = 8, kOffSlotCount = 12, kOffSlotStride = 16,
                 kOffMaxPayload = 20, kOffLatest = 24, kOffState = 28, kOffPublisherId = 32;
// Slot header offsets (timestamp u64).
constexpr size_t kOffLock = 0, kOffSequence = 4, kOffTimestamp = 8, kOffWidth = 16, kOffHeight = 20, kOffStride = 24,
                 kOffFormat = 28, kOffPayloadBytes = 32;

// Bytes a ring of `slots` slots of up to `max_payload` pixel bytes needs.
constexpr size_t bytesFor(uint32_t slots, uint32_t max_payload) noexcept {
    return kFileHeaderBytes + static_cast<size_t>(slots) * (kSlotHeaderBytes + ((max_payload + 63u) & ~63u));
}
}  // namespace ring

class FrameRingWriter {
public:
    // Lays out a fresh ring in `memory` (live, no frame yet). kInvalid when it does not fit or
    // slot_count is under 2 (a reader copying the newest slot needs the writer elsewhere).
    [[nodiscard]] common::Status init(common::ByteSpan memory, uint32_t slot_count, uint32_t max_payload,
                                      uint32_t publisher_id = 0) noexcept;
    // Publishes one frame with the next sequence number (from 1). kInvalid for an image without
    // pixels or larger than a slot.
    [[nodiscard]] common::Status publish(const Image& image, uint64_t timestamp_us) noexcept;
    // Marks the ring closed: readers report the camera gone instead of waiting for staleness.
    void close() noexcept;
    uint32_t published() const noexcept { return m_sequence; }

private:
    uint8_t* m_base = nullptr;
    uint32_t m_slots = 0;
    uint32_t m_stride = 0;
    uint32_t m_maxPayload = 0;
    uint32_t m_sequence = 0;
};

// Reads the newest frame out of a ring another party writes.
class FrameRingReader {
public:
    enum class Result : uint8_t {
        kFrame,      // copied into the buffer
        kNoNewFrame, // nothing newer than the last one read (or none yet)
        kRaced,      // the writer overwrote the slot during the copy; try again next time
        kClosed,     // the publisher closed the ring
        kBadRing,    // not a ring of this version, or its sizes do not fit the mapping
        kTooSmall,   // the caller's buffer cannot hold the frame
    };
    // Checks the header of a mapping of `ring_bytes`; kBadRing if it is not a usable ring.
    Result attach(const uint8_t* ring, size_t ring_bytes) noexcept;
    void detach() noexcept { m_base = nullptr; }
    bool attached() const noexcept { return m_base != nullptr; }
    // Copies the newest frame if it is newer than the last one read.
    Result readNewest(FrameBuffer& dst) noexcept;
    uint32_t lastSequence() const noexcept { return m_last; }
    uint32_t publisherId() const noexcept;

private:
    const uint8_t* m_base = nullptr;
    uint32_t m_slots = 0;
    uint32_t m_stride = 0;
    uint32_t m_maxPayload = 0;
    uint32_t m_last = 0;
    uint32_t m_lastPublisher = 0;
};

}  // namespace hal::sim
