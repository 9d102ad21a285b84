// SPDX-License-Identifier: MIT
#include "hal/linux/test/FakeV4l2Device.hpp"

#include <cerrno>

namespace hal::linux::test {

namespace {
constexpr off_t kOffsetStride = 0x100000;  // each buffer's mmap cookie, as drivers page-align them
constexpr uint64_t kFramePeriodUs = 33333;
}  // namespace

int FakeV4l2Device::open(const char*) noexcept {
    if (open_error != 0) return -open_error;
    m_open = true;
    return 0;
}

void FakeV4l2Device::close() noexcept {
    m_open = false;
    m_streaming = false;
}

void FakeV4l2Device::failNext(unsigned long request, int err) noexcept {
    m_failRequest = request;
    m_failErr = err;
}

int FakeV4l2Device::ioctl(unsigned long request, void* arg) noexcept {
    if (!m_open) return -EBADF;
    if (m_unplugged) return -ENODEV;
    if (m_failErr != 0 && request == m_failRequest) {
        const int err = m_failErr;
        m_failErr = 0;
        return -err;
    }
    switch (request) {
        case VIDIOC_QUERYCAP: {
            auto* cap = static_cast<v4l2_capability*>(arg);
            *cap = v4l2_capability{};
            cap->capabilities = capabilities;
            return 0;
        }
        case VIDIOC_ENUM_FMT: return enumFormat(*static_cast<v4l2_fmtdesc*>(arg));
        case VIDIOC_S_FMT: return setFormat(*static_cast<v4l2_format*>(arg));
        case VIDIOC_S_PARM: return 0;
        case VIDIOC_REQBUFS: return requestBuffers(*static_cast<v4l2_requestbuffers*>(arg));
        case VIDIOC_QUERYBUF: return queryBuffer(*static_cast<v4l2_buffer*>(arg));
        case VIDIOC_QBUF: return queueBuffer(*static_cast<v4l2_buffer*>(arg));
        case VIDIOC_DQBUF: return dequeueBuffer(*static_cast<v4l2_buffer*>(arg));
        case VIDIOC_STREAMON: m_streaming = true; return 0;
        case VIDIOC_STREAMOFF:
            m_streaming = false;
            m_queued.clear();
            m_done.clear();
            return 0;
        default: return -ENOTTY;
    }
}

int FakeV4l2Device::enumFormat(v4l2_fmtdesc& d) noexcept {
    if (d.index >= offered.size()) return -EINVAL;
    d.pixelformat = offered[d.index];
    return 0;
}

// Like a real driver: clamp to the largest mode, fill pitch and size, never fail on size.
int FakeV4l2Device::setFormat(v4l2_format& f) noexcept {
    v4l2_pix_format& p = f.fmt.pix;
    bool known = false;
    for (uint32_t o : offered) known = known || o == p.pixelformat;
    if (!known) p.pixelformat = offered.empty() ? V4L2_PIX_FMT_YUYV : offered[0];
    if (replace_fourcc != 0) p.pixelformat = replace_fourcc;
    if (p.width > max_width_px) p.width = max_width_px;
    if (p.height > max_height_px) p.height = max_height_px;
    if (p.pixelformat == V4L2_PIX_FMT_MJPEG) {
        p.bytesperline = 0;
        p.sizeimage = p.width * p.height;  // a generous bound on one JPEG
    } else {
        p.bytesperline = report_zero_bytesperline ? 0 : p.width * 2 + line_padding_bytes;
        p.sizeimage = (p.width * 2 + line_padding_bytes) * p.height;
    }
    m_pix = p;
    return 0;
}

int FakeV4l2Device::requestBuffers(v4l2_requestbuffers& r) noexcept {
    if (r.memory != V4L2_MEMORY_MMAP) return -EINVAL;
    if (m_mappings > 0 && r.count == 0) return -EBUSY;  // buffers still mapped
    m_queued.clear();
    m_done.clear();
    if (r.count > 0 && grant_buffers != 0) r.count = grant_buffers;
    m_buffers.assign(r.count, std::vector<uint8_t>(m_pix.sizeimage));
    return 0;
}

int FakeV4l2Device::queryBuffer(v4l2_buffer& b) noexcept {
    if (b.index >= m_buffers.size()) return -EINVAL;
    b.length = static_cast<uint32_t>(m_buffers[b.index].size());
    b.m.offset = static_cast<uint32_t>(b.index * kOffsetStride);
    return 0;
}

int FakeV4l2Device::queueBuffer(const v4l2_buffer& b) noexcept {
    if (b.index >= m_buffers.size()) return -EINVAL;
    for (uint32_t q : m_queued) {
        if (q == b.index) return -EINVAL;
    }
    m_queued.push_back(b.index);
    return 0;
}

int FakeV4l2Device::dequeueBuffer(v4l2_buffer& b) noexcept {
    if (!m_streaming) return -EINVAL;
    if (m_done.empty()) return -EAGAIN;
    const Done d = m_done.front();
    m_done.pop_front();
    b.index = d.index;
    b.bytesused = d.bytes_used;
    b.sequence = d.sequence;
    b.flags = d.flags;
    b.timestamp.tv_sec = static_cast<decltype(b.timestamp.tv_sec)>(d.timestamp_us / 1000000u);
    b.timestamp.tv_usec = static_cast<decltype(b.timestamp.tv_usec)>(d.timestamp_us % 1000000u);
    return 0;
}

void* FakeV4l2Device::map(size_t length, off_t offset) noexcept {
    const size_t index = static_cast<size_t>(offset / kOffsetStride);
    if (!m_open || offset % kOffsetStride != 0 || index >= m_buffers.size() ||
        length > m_buffers[index].size()) {
        return nullptr;
    }
    ++m_mappings;
    return m_buffers[index].data();
}

void FakeV4l2Device::unmap(void* addr, size_t) noexcept {
    if (addr != nullptr) --m_mappings;
}

bool FakeV4l2Device::produce(uint8_t fill, uint32_t flags, bool short_frame) {
    const uint32_t sequence = m_sequence++;
    const uint64_t t_us = m_time_us;
    m_time_us += kFramePeriodUs;
    if (!m_streaming || m_queued.empty()) {
        ++m_dropped;
        return false;
    }
    const uint32_t index = m_queued.front();
    m_queued.pop_front();
    std::vector<uint8_t>& buf = m_buffers[index];
    const bool mjpeg = m_pix.pixelformat == V4L2_PIX_FMT_MJPEG;
    uint32_t used = mjpeg ? mjpeg_bytes : m_pix.sizeimage;
    if (short_frame) used /= 2;
    for (uint32_t i = 0; i < used; ++i) buf[i] = static_cast<uint8_t>(fill + i);
    const uint32_t ts = monotonic_timestamps ? V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC : V4L2_BUF_FLAG_TIMESTAMP_UNKNOWN;
    m_done.push_back(Done{index, used, sequence, flags | ts, t_us});
    return true;
}

bool FakeV4l2Device::produceFrame(uint8_t fill) { return produce(fill, 0, false); }
bool FakeV4l2Device::produceErroredFrame() { return produce(0, V4L2_BUF_FLAG_ERROR, false); }
bool FakeV4l2Device::produceShortFrame() { return produce(0, 0, true); }

}  // namespace hal::linux::test
