// SPDX-License-Identifier: MIT
#include "hal/sim/FrameRing.hpp"

#include <cstring>

namespace hal::sim {

using common::Status;

namespace {

// Header words another process changes under us are read and written with the compiler's
// atomic builtins: the ring is raw shared memory, not a C++ object, so std::atomic has no home.
uint32_t loadAcquire(const uint8_t* p) noexcept {
    return __atomic_load_n(reinterpret_cast<const uint32_t*>(p), __ATOMIC_ACQUIRE);
}
uint32_t loadRelaxed(const uint8_t* p) noexcept {
    return __atomic_load_n(reinterpret_cast<const uint32_t*>(p), __ATOMIC_RELAXED);
}
void storeRelease(uint8_t* p, uint32_t v) noexcept { __atomic_store_n(reinterpret_cast<uint32_t*>(p), v, __ATOMIC_RELEASE); }
void storeRelaxed(uint8_t* p, uint32_t v) noexcept { __atomic_store_n(reinterpret_cast<uint32_t*>(p), v, __ATOMIC_RELAXED); }

void put32(uint8_t* p, uint32_t v) noexcept { std::memcpy(p, &v, sizeof v); }
void put64(uint8_t* p, uint64_t v) noexcept { std::memcpy(p, &v, sizeof v); }
uint32_t get32(const uint8_t* p) noexcept {
    uint32_t v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
uint64_t get64(const uint8_t* p) noexcept {
    uint64_t v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

uint32_t slotStride(uint32_t max_payload) noexcept { return ring::kSlotHeaderBytes + ((max_payload + 63u) & ~63u); }

}  // namespace

Status FrameRingWriter::init(common::ByteSpan memory, uint32_t slot_count, uint32_t max_payload,
                             uint32_t publisher_id) noexcept {
    if (memory.data() == nullptr || slot_count < 2 || max_payload == 0 ||
        memory.size() < ring::bytesFor(slot_count, max_payload) ||
        reinterpret_cast<uintptr_t>(memory.data()) % 8 != 0) {
        return Status::kInvalid;
    }
    m_base = memory.data();
    m_slots = slot_count;
    m_stride = slotStride(max_payload);
    m_maxPayload = max_payload;
    m_sequence = 0;
    storeRelease(m_base + ring::kOffMagic, 0);  // a reader must not trust a half-written header
    std::memset(m_base + 4, 0, ring::kFileHeaderBytes - 4);
    for (uint32_t s = 0; s < slot_count; ++s) {
        std::memset(m_base + ring::kFileHeaderBytes + static_cast<size_t>(s) * m_stride, 0, ring::kSlotHeaderBytes);
    }
    put32(m_base + ring::kOffVersion, ring::kVersion);
    put32(m_base + ring::kOffHeaderBytes, ring::kFileHeaderBytes);
    put32(m_base + ring::kOffSlotCount, slot_count);
    put32(m_base + ring::kOffSlotStride, m_stride);
    put32(m_base + ring::kOffMaxPayload, max_payload);
    put32(m_base + ring::kOffPublisherId, publisher_id);
    storeRelaxed(m_base + ring::kOffLatest, 0);
    storeRelaxed(m_base + ring::kOffState, ring::kStateLive);
    storeRelease(m_base + ring::kOffMagic, ring::kMagic);  // last: a reader trusts the rest once it sees it
    return Status::kOk;
}

Status FrameRingWriter::publish(const Image& image, uint64_t timestamp_us) noexcept {
    if (m_base == nullptr) return Status::kNotOpen;
    const uint64_t row = static_cast<uint64_t>(image.width_px) * bytesPerPixel(image.format);
    if (image.data == nullptr || image.width_px == 0 || image.height_px == 0 || image.stride_bytes < row ||
        image.bytes() > m_maxPayload) {
        return Status::kInvalid;
    }
    if (++m_sequence == 0) m_sequence = 1;  // 0 means "no frame yet"
    uint8_t* slot = m_base + ring::kFileHeaderBytes + static_cast<size_t>(m_sequence % m_slots) * m_stride;
    const uint32_t lock = loadRelaxed(slot + ring::kOffLock);
    storeRelaxed(slot + ring::kOffLock, lock + 1);  // odd: being written
    __atomic_thread_fence(__ATOMIC_RELEASE);
    put32(slot + ring::kOffSequence, m_sequence);
    put64(slot + ring::kOffTimestamp, timestamp_us);
    put32(slot + ring::kOffWidth, image.width_px);
    put32(slot + ring::kOffHeight, image.height_px);
    put32(slot + ring::kOffStride, image.stride_bytes);
    put32(slot + ring::kOffFormat, static_cast<uint32_t>(image.format));
    put32(slot + ring::kOffPayloadBytes, static_cast<uint32_t>(image.bytes()));
    std::memcpy(slot + ring::kSlotHeaderBytes, image.data, image.bytes());
    storeRelease(slot + ring::kOffLock, lock + 2);  // even: complete
    storeRelease(m_base + ring::kOffLatest, m_sequence);
    return Status::kOk;
}

void FrameRingWriter::close() noexcept {
    if (m_base != nullptr) storeRelease(m_base + ring::kOffState, ring::kStateClosed);
}

FrameRingReader::Result FrameRingReader::attach(const uint8_t* base, size_t ring_bytes) noexcept {
    m_base = nullptr;
    if (base == nullptr || ring_bytes < ring::kFileHeaderBytes || loadAcquire(base + ring::kOffMagic) != ring::kMagic) {
        return Result::kBadRing;
    }
    const uint32_t slots = get32(base + ring::kOffSlotCount), stride = get32(base + ring::kOffSlotStride);
    const uint32_t max_payload = get32(base + ring::kOffMaxPayload);
    if (get32(base + ring::kOffVersion) != ring::kVersion || get32(base + ring::kOffHeaderBytes) != ring::kFileHeaderBytes ||
        slots < 2 || slots > 64 || max_payload == 0 || stride != slotStride(max_payload) ||
        ring::bytesFor(slots, max_payload) > ring_bytes) {
        return Result::kBadRing;
    }
    // A different publisher numbers its frames from 1 again.
    if (m_lastPublisher != get32(base + ring::kOffPublisherId)) m_last = 0;
    m_lastPublisher = get32(base + ring::kOffPublisherId);
    m_base = base;
    m_slots = slots;
    m_stride = stride;
    m_maxPayload = max_payload;
    return Result::kFrame;
}

uint32_t FrameRingReader::publisherId() const noexcept { return m_lastPublisher; }

FrameRingReader::Result FrameRingReader::readNewest(FrameBuffer& dst) noexcept {
    if (m_base == nullptr) return Result::kBadRing;
    if (loadAcquire(m_base + ring::kOffState) == ring::kStateClosed) return Result::kClosed;
    const uint32_t newest = loadAcquire(m_base + ring::kOffLatest);
    if (newest == 0 || newest == m_last) return Result::kNoNewFrame;
    const uint8_t* slot = m_base + ring::kFileHeaderBytes + static_cast<size_t>(newest % m_slots) * m_stride;
    const uint32_t lock = loadAcquire(slot + ring::kOffLock);
    if ((lock & 1u) != 0 || get32(slot + ring::kOffSequence) != newest) return Result::kRaced;
    const uint32_t width = get32(slot + ring::kOffWidth), height = get32(slot + ring::kOffHeight);
    const uint32_t stride = get32(slot + ring::kOffStride), format = get32(slot + ring::kOffFormat);
    const uint32_t bytes = get32(slot + ring::kOffPayloadBytes);
    const uint64_t timestamp = get64(slot + ring::kOffTimestamp);
    if (format > static_cast<uint32_t>(PixelFormat::kYuyv) || bytes > m_maxPayload || width == 0 ||
        static_cast<uint64_t>(stride) * height != bytes ||
        static_cast<uint64_t>(width) * bytesPerPixel(static_cast<PixelFormat>(format)) > stride) {
        return Result::kBadRing;
    }
    if (dst.data == nullptr || dst.capacity < bytes) return Result::kTooSmall;
    std::memcpy(dst.data, slot + ring::kSlotHeaderBytes, bytes);
    __atomic_thread_fence(__ATOMIC_ACQUIRE);
    if (loadRelaxed(slot + ring::kOffLock) != lock) return Result::kRaced;  // torn: the writer lapped us
    dst.width_px = width;
    dst.height_px = height;
    dst.stride_bytes = stride;
    dst.format = static_cast<PixelFormat>(format);
    dst.timestamp_us = timestamp;
    dst.sequence = newest;
    m_last = newest;
    return Result::kFrame;
}

}  // namespace hal::sim
