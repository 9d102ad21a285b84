// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Span.hpp"
#include "common/Status.hpp"
#include "vision/Model.hpp"
#include "vision/SsdDecoder.hpp"

namespace vision {

// vision/ sees camera frames as plain views (it does not include the HAL); the firmware maps
// hal::FrameBuffer onto this.
enum class PixelLayout : uint8_t { kRgb24, kYuyv, kGray8 };

struct ImageView {
    const uint8_t* data = nullptr;
    uint32_t width_px = 0;
    uint32_t height_px = 0;
    uint32_t stride_bytes = 0;
    PixelLayout layout = PixelLayout::kRgb24;
};

// Region of interest in frame pixels; a zero width or height means the whole frame.
struct Roi {
    uint32_t x_px = 0;
    uint32_t y_px = 0;
    uint32_t width_px = 0;
    uint32_t height_px = 0;
};

// A box in frame pixels.
struct PixelBox {
    float xmin_px = 0.0f;
    float ymin_px = 0.0f;
    float xmax_px = 0.0f;
    float ymax_px = 0.0f;
};

constexpr uint32_t kMaxModelSide_px = 1024;

// Camera frame (640x480 YUYV, RGB or grey) -> the model's int8 input: optional region of
// interest, bilinear resize with half-pixel centres in 8-bit fixed point (same bits on every
// target), YUYV -> RGB (BT.601 limited range, integer), normalisation and quantisation by a
// 256-entry table built at init. Writes into the caller's buffer (the engine's input tensor).
class Preprocess {
public:
    [[nodiscard]] common::Status init(const TensorInfo& input, float mean, float std) noexcept;

    [[nodiscard]] common::Status run(const ImageView& frame, const Roi& roi,
                                     common::Span<int8_t> out) noexcept;

    // Maps a normalised model box back to frame pixels through the last run's region.
    PixelBox toFrame(const Box& box) const noexcept;

private:
    bool validate(const ImageView& frame, const Roi& roi, size_t outBytes) const noexcept;
    void buildTaps(uint32_t src, uint32_t dst, uint16_t* i0, uint8_t* frac) const noexcept;
    void resizeRgbLike(const ImageView& frame, int8_t* out) const noexcept;

    Shape m_shape;
    int8_t m_quant[256] = {};
    Roi m_roi;
    // Per output column and row: first source index (relative to the ROI) and weight of the next.
    uint16_t m_x0[kMaxModelSide_px] = {};
    uint8_t m_fx[kMaxModelSide_px] = {};
    uint16_t m_y0[kMaxModelSide_px] = {};
    uint8_t m_fy[kMaxModelSide_px] = {};
};

}  // namespace vision
