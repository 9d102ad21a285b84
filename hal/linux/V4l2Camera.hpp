// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Status.hpp"
#include "hal/Camera.hpp"
#include "hal/Clock.hpp"
#include "hal/linux/V4l2Device.hpp"
#include "hal/linux/V4l2Format.hpp"

namespace hal::linux {

constexpr uint32_t kMaxV4l2Buffers = 8;

// A V4L2 capture camera with mmap streaming. The ring is the driver's own: buffer_count mmap'd
// buffers, all queued to the driver except the newest captured one, which is held until
// latest() copies it out (then it goes back). There is no capture thread: latest() (or pump())
// drains every finished buffer without blocking, keeps the newest and requeues the rest at once
// (counted as superseded). Called at the camera's rate, as the executive's cam_grab task is, the
// frame handed out is never older than one frame period; called slower than buffer_count
// periods, the driver runs out of buffers and drops frames itself (counted from sequence gaps).
// YUYV frames are copied as PixelFormat::kYuyv. MJPEG (only with allow_mjpeg) is handed on
// still compressed: stride_bytes is 0 (so FrameBuffer::bytes() is 0) and lastPayloadBytes()
// gives the JPEG length, because hal::PixelFormat has no compressed format yet.
class V4l2Camera final : public Camera {
public:
    struct Counters {
        uint32_t captured = 0;        // buffers dequeued with a good frame
        uint32_t delivered = 0;       // frames copied out by latest()
        uint32_t superseded = 0;      // captured but replaced by a newer one before latest()
        uint32_t driver_dropped = 0;  // gaps in the driver's sequence numbers
        uint32_t corrupt = 0;         // buffers flagged as errored or short, never delivered
        uint32_t io_errors = 0;       // failed ioctls while streaming
    };

    V4l2Camera(V4l2Device& device, Clock& clock) noexcept : m_dev(device), m_clock(clock) {}
    ~V4l2Camera() noexcept { close(); }
    V4l2Camera(const V4l2Camera&) = delete;
    V4l2Camera& operator=(const V4l2Camera&) = delete;

    // kOk and streaming; kNotOpen when the node does not exist; kUnsupported when the device
    // cannot stream YUYV/MJPEG; kInvalid for a bad config; kIoError otherwise. See lastError().
    [[nodiscard]] common::Status open(const char* path, const V4l2Config& config) noexcept;
    void close() noexcept;

    common::Status latest(FrameBuffer& dst) noexcept override;
    // Drains finished buffers without copying; latest() calls it, a caller may call it more often.
    [[nodiscard]] common::Status pump() noexcept;

    bool isOpen() const noexcept { return m_open; }
    const V4l2Format& format() const noexcept { return m_format; }
    uint32_t bufferCount() const noexcept { return m_count; }
    size_t lastPayloadBytes() const noexcept { return m_lastPayload; }
    const Counters& counters() const noexcept { return m_counters; }
    const char* lastError() const noexcept { return m_error; }

private:
    struct Slot {
        void* start = nullptr;
        size_t length = 0;
    };
    struct Held {
        bool valid = false;
        uint32_t index = 0;
        uint32_t bytes_used = 0;
        uint32_t sequence = 0;
        uint64_t timestamp_us = 0;
    };

    common::Status startStreaming(const V4l2Config& config) noexcept;
    common::Status mapBuffers() noexcept;
    common::Status requeue(uint32_t index) noexcept;
    common::Status retryUnqueued() noexcept;
    common::Status dequeueOne(bool& got) noexcept;
    common::Status deviceError(const char* step, int err) noexcept;
    common::Status failOpen(const char* step, int err, common::Status s) noexcept;

    V4l2Device& m_dev;
    Clock& m_clock;
    bool m_open = false;
    bool m_deviceOpen = false;
    bool m_streaming = false;
    bool m_driverTimestamps = true;
    bool m_haveSequence = false;
    uint32_t m_lastSequence = 0;
    uint32_t m_count = 0;
    uint32_t m_unqueued = 0;  // bitmask of buffers a failed QBUF left with us
    Slot m_slots[kMaxV4l2Buffers];
    Held m_held;
    V4l2Format m_format;
    size_t m_lastPayload = 0;
    Counters m_counters;
    char m_path[64] = "";
    char m_error[160] = "";
};

}  // namespace hal::linux
