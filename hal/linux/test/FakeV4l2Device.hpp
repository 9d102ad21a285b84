// SPDX-License-Identifier: MIT
#pragma once
#include <linux/videodev2.h>

#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "hal/linux/V4l2Device.hpp"

namespace hal::linux::test {

// A scripted V4L2 capture driver. Its personality (formats offered, largest size, line padding,
// buffers granted) is set before open; while streaming, the test produces frames one by one,
// which fill the oldest queued buffer exactly as a driver would, or are dropped (with the
// sequence number still advancing) when no buffer is queued. Errors can be injected per ioctl.
class FakeV4l2Device final : public V4l2Device {
public:
    // Personality.
    std::vector<uint32_t> offered{V4L2_PIX_FMT_YUYV};
    uint32_t max_width_px = 640;
    uint32_t max_height_px = 480;
    uint32_t line_padding_bytes = 0;
    bool report_zero_bytesperline = false;
    uint32_t replace_fourcc = 0;  // S_FMT answers with this format instead (0: keep)
    uint32_t grant_buffers = 0;   // 0: as many as asked
    uint32_t capabilities = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING;
    int open_error = 0;           // errno open() reports (0: success)
    bool monotonic_timestamps = true;
    uint32_t mjpeg_bytes = 1500;  // payload of each produced MJPEG frame

    ~FakeV4l2Device() noexcept = default;

    int open(const char* path) noexcept override;
    void close() noexcept override;
    int ioctl(unsigned long request, void* arg) noexcept override;
    void* map(size_t length, off_t offset) noexcept override;
    void unmap(void* addr, size_t length) noexcept override;

    // Capture one frame whose bytes are fill + i; false when the driver had to drop it.
    bool produceFrame(uint8_t fill);
    // Capture one frame the driver marks V4L2_BUF_FLAG_ERROR, or one shorter than a whole image.
    bool produceErroredFrame();
    bool produceShortFrame();
    // From now on every call fails with ENODEV, as after a USB camera is pulled out.
    void unplug() noexcept { m_unplugged = true; }
    // The next call of `request` fails with -err (once).
    void failNext(unsigned long request, int err) noexcept;

    bool isOpen() const noexcept { return m_open; }
    bool streaming() const noexcept { return m_streaming; }
    size_t queued() const noexcept { return m_queued.size(); }
    size_t done() const noexcept { return m_done.size(); }
    size_t buffers() const noexcept { return m_buffers.size(); }
    int mappings() const noexcept { return m_mappings; }
    uint32_t dropped() const noexcept { return m_dropped; }
    const v4l2_pix_format& pix() const noexcept { return m_pix; }
    uint64_t nextTimestampUs() const noexcept { return m_time_us; }

private:
    struct Done {
        uint32_t index;
        uint32_t bytes_used;
        uint32_t sequence;
        uint32_t flags;
        uint64_t timestamp_us;
    };
    int setFormat(v4l2_format& f) noexcept;
    int requestBuffers(v4l2_requestbuffers& r) noexcept;
    int queryBuffer(v4l2_buffer& b) noexcept;
    int queueBuffer(const v4l2_buffer& b) noexcept;
    int dequeueBuffer(v4l2_buffer& b) noexcept;
    int enumFormat(v4l2_fmtdesc& d) noexcept;
    bool produce(uint8_t fill, uint32_t flags, bool short_frame);

    bool m_open = false;
    bool m_streaming = false;
    bool m_unplugged = false;
    unsigned long m_failRequest = 0;
    int m_failErr = 0;
    v4l2_pix_format m_pix{};
    std::vector<std::vector<uint8_t>> m_buffers;
    std::deque<uint32_t> m_queued;
    std::deque<Done> m_done;
    int m_mappings = 0;
    uint32_t m_sequence = 0;
    uint32_t m_dropped = 0;
    uint64_t m_time_us = 1000000;
};

}  // namespace hal::linux::test
