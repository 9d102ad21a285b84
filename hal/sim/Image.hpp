// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "hal/Frame.hpp"

namespace hal::sim {

// A caller-owned still image (a view: the camera never copies or frees the pixels).
struct Image {
    const uint8_t* data = nullptr;
    uint32_t width_px = 0;
    uint32_t height_px = 0;
    uint32_t stride_bytes = 0;
    PixelFormat format = PixelFormat::kGray8;
    size_t bytes() const noexcept { return static_cast<size_t>(stride_bytes) * height_px; }
};

}  // namespace hal::sim
