// SPDX-License-Identifier: MIT
#include "hal/opencv/VideoFileCamera.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace hal::opencv {

struct VideoFileCamera::Impl {
    cv::VideoCapture capture;
    cv::Mat bgr;
    cv::Mat rgb;
    std::string path;
};

VideoFileCamera::VideoFileCamera(Clock& clock) noexcept : m_clock(clock) {}
VideoFileCamera::~VideoFileCamera() = default;

common::Status VideoFileCamera::open(const char* path, bool loop) noexcept {
    struct stat st {};
    if (::stat(path, &st) != 0 || !S_ISREG(st.st_mode)) {
        // Checked here so a missing file is one clear line, not OpenCV's backend chatter.
        std::snprintf(m_error, sizeof m_error, "cannot open video %s: %s", path,
                      errno != 0 ? std::strerror(errno) : "not a regular file");
        return common::Status::kNotOpen;
    }
    try {
        m_impl = std::make_unique<Impl>();
        m_impl->path = path;
        if (!m_impl->capture.open(path)) {
            std::snprintf(m_error, sizeof m_error, "cannot open video %s", path);
            return common::Status::kNotOpen;
        }
        const double fps = m_impl->capture.get(cv::CAP_PROP_FPS);
        m_fps = fps > 0.5 && fps < 1000 ? fps : 30.0;
        if (!m_impl->capture.read(m_impl->bgr) || m_impl->bgr.empty()) {
            std::snprintf(m_error, sizeof m_error, "video %s has no decodable frame", path);
            return common::Status::kNotOpen;
        }
        m_index = 0;
        m_decoded = 1;
        m_loop = loop;
        m_open = true;
        m_start_us = m_clock.nowUs();
        return common::Status::kOk;
    } catch (const std::exception& e) {
        std::snprintf(m_error, sizeof m_error, "video %s: %s", path, e.what());
        return common::Status::kNotOpen;
    }
}

common::Status VideoFileCamera::latest(FrameBuffer& dst) noexcept {
    if (!m_open) return common::Status::kNotOpen;
    try {
        const double elapsed_s = static_cast<double>(m_clock.nowUs() - m_start_us) * 1e-6;
        const auto due = static_cast<int64_t>(elapsed_s * m_fps);
        if (due == static_cast<int64_t>(m_delivered_index)) return common::Status::kWouldBlock;
        while (m_index < due) {  // decode forward to the frame whose time has come
            if (!m_impl->capture.read(m_impl->bgr) || m_impl->bgr.empty()) {
                if (!m_loop) {
                    m_open = false;
                    std::snprintf(m_error, sizeof m_error, "end of video %s", m_impl->path.c_str());
                    return common::Status::kNotOpen;
                }
                m_impl->capture.set(cv::CAP_PROP_POS_FRAMES, 0);
                continue;
            }
            ++m_index;
            ++m_decoded;
            if (m_index < due) ++m_skipped;
        }
        cv::cvtColor(m_impl->bgr, m_impl->rgb, cv::COLOR_BGR2RGB);
        const auto w = static_cast<uint32_t>(m_impl->rgb.cols), h = static_cast<uint32_t>(m_impl->rgb.rows);
        const size_t bytes = static_cast<size_t>(w) * h * 3;
        if (dst.data == nullptr || dst.capacity < bytes) return common::Status::kInvalid;
        for (uint32_t y = 0; y < h; ++y) std::memcpy(dst.data + static_cast<size_t>(y) * w * 3, m_impl->rgb.ptr(static_cast<int>(y)), static_cast<size_t>(w) * 3);
        dst.width_px = w;
        dst.height_px = h;
        dst.stride_bytes = w * 3;
        dst.format = PixelFormat::kRgb24;
        dst.sequence = static_cast<uint32_t>(m_index);
        dst.timestamp_us = m_start_us + static_cast<uint64_t>(static_cast<double>(m_index) / m_fps * 1e6);
        m_delivered_index = static_cast<uint32_t>(due);
        return common::Status::kOk;
    } catch (const std::exception& e) {
        std::snprintf(m_error, sizeof m_error, "video decode: %s", e.what());
        return common::Status::kIoError;
    }
}

}  // namespace hal::opencv
