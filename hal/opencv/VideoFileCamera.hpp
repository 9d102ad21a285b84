// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <memory>

#include "hal/Camera.hpp"
#include "hal/Clock.hpp"

namespace hal::opencv {

// A camera that replays a video file (or an image sequence pattern) at the file's frame rate on
// the injected clock, converted to RGB24 at the file's size. Frames are decoded on demand into
// one internal frame; latest() hands out the newest frame whose time has come (earlier ones
// that were never asked for are counted as dropped, as a real camera would drop them). At the
// end of the file the camera reports kNotOpen, or loops when asked to.
class VideoFileCamera final : public Camera {
public:
    VideoFileCamera(Clock& clock) noexcept;
    ~VideoFileCamera();
    VideoFileCamera(const VideoFileCamera&) = delete;
    VideoFileCamera& operator=(const VideoFileCamera&) = delete;

    // kOk, or kNotOpen (lastError() says why) for a missing or undecodable file.
    [[nodiscard]] common::Status open(const char* path, bool loop = false) noexcept;
    common::Status latest(FrameBuffer& dst) noexcept override;

    const char* lastError() const noexcept { return m_error; }
    double fps() const noexcept { return m_fps; }
    uint32_t framesDecoded() const noexcept { return m_decoded; }
    uint32_t framesSkipped() const noexcept { return m_skipped; }

private:
    struct Impl;
    Clock& m_clock;
    std::unique_ptr<Impl> m_impl;
    double m_fps = 30.0;
    bool m_loop = false;
    bool m_open = false;
    uint64_t m_start_us = 0;
    int64_t m_index = -1;  // frame currently decoded
    uint32_t m_decoded = 0;
    uint32_t m_skipped = 0;
    uint32_t m_delivered_index = UINT32_MAX;
    char m_error[160] = "";
};

}  // namespace hal::opencv
