// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "common/Status.hpp"
#include "hal/linux/V4l2Device.hpp"

namespace hal::linux {

struct V4l2Config {
    uint32_t width_px = 640;
    uint32_t height_px = 480;
    uint32_t fps = 30;
    uint32_t buffer_count = 4;       // driver buffers in the mmap ring (2..kMaxV4l2Buffers)
    bool allow_mjpeg = false;        // accept an MJPEG-only camera, frames stay compressed
    bool driver_timestamps = true;   // use the driver's CLOCK_MONOTONIC capture time if it has one
};

// What the driver agreed to: it may adjust the size (nearest mode) and fill in the line pitch.
struct V4l2Format {
    uint32_t fourcc = 0;
    uint32_t width_px = 0;
    uint32_t height_px = 0;
    uint32_t stride_bytes = 0;  // 0 for compressed formats
    uint32_t image_bytes = 0;   // the most one frame can take (sizeimage)
    bool compressed = false;
};

// Why a step failed: a fixed phrase and, when the driver refused, its errno (else 0).
struct V4l2Failure {
    const char* step = "";
    int err = 0;
};

// Checks the node is a streaming capture device, picks YUYV (else MJPEG if allowed), asks for the
// configured size and frame rate, and reports what the driver actually set.
[[nodiscard]] common::Status negotiateV4l2Format(V4l2Device& dev, const V4l2Config& config,
                                                 V4l2Format& out, V4l2Failure& why) noexcept;

}  // namespace hal::linux
