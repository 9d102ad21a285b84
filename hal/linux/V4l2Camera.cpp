// SPDX-License-Identifier: MIT
#include "hal/linux/V4l2Camera.hpp"

#include <linux/videodev2.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "hal/linux/ErrorText.hpp"

namespace hal::linux {

using common::Status;

namespace {

v4l2_buffer mmapBuffer(uint32_t index) noexcept {
    v4l2_buffer buf{};
    buf.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buf.memory = V4L2_MEMORY_MMAP;
    buf.index = index;
    return buf;
}

bool deviceGone(int err) noexcept { return err == ENODEV || err == ENXIO; }

uint64_t toUs(const timeval& tv) noexcept {
    return static_cast<uint64_t>(tv.tv_sec) * 1000000u + static_cast<uint64_t>(tv.tv_usec);
}

}  // namespace

Status V4l2Camera::failOpen(const char* step, int err, Status s) noexcept {
    if (err != 0) {
        formatError(m_error, step, m_path, err);
    } else {
        formatMessage(m_error, "open", m_path, step);
    }
    close();
    return s;
}

Status V4l2Camera::open(const char* path, const V4l2Config& config) noexcept {
    close();
    std::snprintf(m_path, sizeof m_path, "%s", path != nullptr ? path : "");
    if (path == nullptr || path[0] == '\0') return failOpen("empty device path", 0, Status::kInvalid);
    if (config.buffer_count < 2 || config.buffer_count > kMaxV4l2Buffers) {
        return failOpen("buffer_count must be 2..8", 0, Status::kInvalid);
    }
    const int rc = m_dev.open(path);
    if (rc != 0) return failOpen("open", -rc, deviceGone(-rc) || rc == -ENOENT ? Status::kNotOpen : Status::kIoError);
    m_deviceOpen = true;
    V4l2Failure why;
    const Status s = negotiateV4l2Format(m_dev, config, m_format, why);
    if (s != Status::kOk) return failOpen(why.step, why.err, s);
    m_driverTimestamps = config.driver_timestamps;
    return startStreaming(config);
}

Status V4l2Camera::startStreaming(const V4l2Config& config) noexcept {
    v4l2_requestbuffers req{};
    req.count = config.buffer_count;
    req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    req.memory = V4L2_MEMORY_MMAP;
    int rc = m_dev.ioctl(VIDIOC_REQBUFS, &req);
    if (rc != 0) return failOpen("VIDIOC_REQBUFS", -rc, Status::kUnsupported);
    // The driver may grant more or fewer buffers than asked; fewer than two cannot stream while
    // one is held, and any beyond our fixed table are simply never queued.
    m_count = req.count < kMaxV4l2Buffers ? req.count : kMaxV4l2Buffers;
    if (m_count < 2) return failOpen("driver granted fewer than 2 buffers", 0, Status::kUnsupported);
    const Status s = mapBuffers();
    if (s != Status::kOk) return s;
    for (uint32_t i = 0; i < m_count; ++i) {
        v4l2_buffer buf = mmapBuffer(i);
        rc = m_dev.ioctl(VIDIOC_QBUF, &buf);
        if (rc != 0) return failOpen("VIDIOC_QBUF", -rc, Status::kIoError);
    }
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    rc = m_dev.ioctl(VIDIOC_STREAMON, &type);
    if (rc != 0) return failOpen("VIDIOC_STREAMON", -rc, Status::kIoError);
    m_streaming = true;
    m_open = true;
    m_error[0] = '\0';
    return Status::kOk;
}

Status V4l2Camera::mapBuffers() noexcept {
    for (uint32_t i = 0; i < m_count; ++i) {
        v4l2_buffer buf = mmapBuffer(i);
        const int rc = m_dev.ioctl(VIDIOC_QUERYBUF, &buf);
        if (rc != 0) return failOpen("VIDIOC_QUERYBUF", -rc, Status::kIoError);
        if (buf.length < m_format.image_bytes) return failOpen("driver buffer smaller than one frame", 0, Status::kIoError);
        void* p = m_dev.map(buf.length, static_cast<off_t>(buf.m.offset));
        if (p == nullptr) return failOpen("mmap of a driver buffer failed", 0, Status::kIoError);
        m_slots[i].start = p;
        m_slots[i].length = buf.length;
    }
    return Status::kOk;
}

void V4l2Camera::close() noexcept {
    if (m_streaming) {
        int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
        (void)m_dev.ioctl(VIDIOC_STREAMOFF, &type);
    }
    for (Slot& slot : m_slots) {
        m_dev.unmap(slot.start, slot.length);
        slot = Slot{};
    }
    if (m_count > 0) {  // give the driver its buffers back so a reopen can ask again
        v4l2_requestbuffers req{};
        req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
        req.memory = V4L2_MEMORY_MMAP;
        (void)m_dev.ioctl(VIDIOC_REQBUFS, &req);
    }
    if (m_deviceOpen) m_dev.close();
    m_open = m_deviceOpen = m_streaming = false;
    m_haveSequence = false;
    m_count = 0;
    m_unqueued = 0;
    m_held = Held{};
}

// ENODEV is the camera unplugged (or its driver unbound): nothing will come back, so the camera
// closes and reports kNotOpen from now on. Anything else is counted and may be transient.
Status V4l2Camera::deviceError(const char* step, int err) noexcept {
    formatError(m_error, step, m_path, err);
    ++m_counters.io_errors;
    if (deviceGone(err)) {
        char keep[sizeof m_error];
        std::memcpy(keep, m_error, sizeof keep);
        close();
        std::memcpy(m_error, keep, sizeof keep);
        return Status::kNotOpen;
    }
    return Status::kIoError;
}

Status V4l2Camera::requeue(uint32_t index) noexcept {
    v4l2_buffer buf = mmapBuffer(index);
    const int rc = m_dev.ioctl(VIDIOC_QBUF, &buf);
    if (rc == 0) {
        m_unqueued &= ~(1u << index);
        return Status::kOk;
    }
    m_unqueued |= 1u << index;  // retried on the next pump so the ring does not shrink
    return deviceError("VIDIOC_QBUF", -rc);
}

Status V4l2Camera::retryUnqueued() noexcept {
    for (uint32_t i = 0; i < m_count && m_unqueued != 0; ++i) {
        if ((m_unqueued & (1u << i)) == 0) continue;
        const Status s = requeue(i);
        if (s != Status::kOk) return s;
    }
    return Status::kOk;
}

Status V4l2Camera::dequeueOne(bool& got) noexcept {
    got = false;
    v4l2_buffer buf = mmapBuffer(0);
    const int rc = m_dev.ioctl(VIDIOC_DQBUF, &buf);
    if (rc == -EAGAIN) return Status::kOk;
    if (rc != 0) return deviceError("VIDIOC_DQBUF", -rc);
    if (buf.index >= m_count) return deviceError("VIDIOC_DQBUF index", EINVAL);
    got = true;
    if (m_haveSequence && buf.sequence > m_lastSequence + 1) {
        m_counters.driver_dropped += buf.sequence - m_lastSequence - 1;
    }
    m_haveSequence = true;
    m_lastSequence = buf.sequence;
    const uint32_t need = m_format.compressed ? 1u : m_format.stride_bytes * m_format.height_px;
    const bool bad = (buf.flags & V4L2_BUF_FLAG_ERROR) != 0 || buf.bytesused < need ||
                     buf.bytesused > m_slots[buf.index].length;
    if (bad) {
        ++m_counters.corrupt;
        return requeue(buf.index);
    }
    ++m_counters.captured;
    if (m_held.valid) {
        ++m_counters.superseded;
        m_held.valid = false;
        const Status s = requeue(m_held.index);
        if (s != Status::kOk) return s;
    }
    const bool monotonic = (buf.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC;
    m_held.valid = true;
    m_held.index = buf.index;
    m_held.bytes_used = m_format.compressed ? buf.bytesused : need;
    m_held.sequence = buf.sequence;
    m_held.timestamp_us = (m_driverTimestamps && monotonic) ? toUs(buf.timestamp) : m_clock.nowUs();
    return Status::kOk;
}

Status V4l2Camera::pump() noexcept {
    if (!m_open) return Status::kNotOpen;
    Status s = retryUnqueued();
    if (s != Status::kOk) return s;
    // Each pass takes one finished buffer; there cannot be more than the ring holds, but a
    // misbehaving driver must not keep us here, hence the fixed bound.
    for (uint32_t pass = 0; pass < 2 * kMaxV4l2Buffers; ++pass) {
        bool got = false;
        s = dequeueOne(got);
        if (s != Status::kOk || !got) return s;
    }
    return Status::kOk;
}

Status V4l2Camera::latest(FrameBuffer& dst) noexcept {
    if (!m_open) return Status::kNotOpen;
    const Status s = pump();
    if (s != Status::kOk) return s;
    if (!m_held.valid) return Status::kWouldBlock;
    const size_t need = m_held.bytes_used;
    if (dst.data == nullptr || dst.capacity < need) return Status::kInvalid;  // frame stays held
    std::memcpy(dst.data, m_slots[m_held.index].start, need);
    dst.width_px = m_format.width_px;
    dst.height_px = m_format.height_px;
    dst.stride_bytes = m_format.stride_bytes;
    dst.format = PixelFormat::kYuyv;
    dst.timestamp_us = m_held.timestamp_us;
    dst.sequence = m_held.sequence;
    m_lastPayload = need;
    ++m_counters.delivered;
    m_held.valid = false;
    // The frame is already the caller's; a failed requeue is retried by the next pump and, if the
    // device is gone, reported by the next call.
    (void)requeue(m_held.index);
    return Status::kOk;
}

}  // namespace hal::linux
