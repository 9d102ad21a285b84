// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

namespace hal {

enum class PixelFormat : uint8_t { kGray8, kRgb24, kYuyv };

constexpr uint32_t bytesPerPixel(PixelFormat f) noexcept {
    return f == PixelFormat::kRgb24 ? 3u : (f == PixelFormat::kYuyv ? 2u : 1u);
}

// A caller-owned frame buffer: the camera copies its newest frame into `data` (capacity bytes).
struct FrameBuffer {
    uint8_t* data = nullptr;
    size_t capacity = 0;
    // Filled by the camera:
    uint32_t width_px = 0;
    uint32_t height_px = 0;
    uint32_t stride_bytes = 0;
    PixelFormat format = PixelFormat::kGray8;
    uint64_t timestamp_us = 0;  // capture time on the module's monotonic clock
    uint32_t sequence = 0;      // increments per captured frame; gaps mean dropped frames
    size_t bytes() const noexcept { return static_cast<size_t>(stride_bytes) * height_px; }
};

}  // namespace hal
