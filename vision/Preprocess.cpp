// SPDX-License-Identifier: MIT
#include "vision/Preprocess.hpp"

#include <cmath>

namespace vision {

using common::Status;

namespace {

struct Rgb {
    int32_t r, g, b;
};

uint8_t clip8(int32_t v) noexcept { return static_cast<uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v)); }

// BT.601 limited range, the integer form of the standard coefficients.
Rgb yuvToRgb(int32_t y, int32_t u, int32_t v) noexcept {
    const int32_t c = 298 * (y - 16), d = u - 128, e = v - 128;
    return Rgb{clip8((c + 409 * e + 128) >> 8), clip8((c - 100 * d - 208 * e + 128) >> 8),
               clip8((c + 516 * d + 128) >> 8)};
}

// Three channels of one source pixel (x relative to the frame) in the frame's layout; for
// YUYV, Y/U/V rather than R/G/B (converted after interpolation).
void fetch(const ImageView& f, const uint8_t* row, uint32_t x, int32_t* px) noexcept {
    switch (f.layout) {
        case PixelLayout::kRgb24:
            px[0] = row[3 * x];
            px[1] = row[3 * x + 1];
            px[2] = row[3 * x + 2];
            break;
        case PixelLayout::kYuyv: {
            const uint32_t pair = (x & ~1u) * 2;
            px[0] = row[2 * x];
            px[1] = row[pair + 1];
            px[2] = row[pair + 3];
            break;
        }
        case PixelLayout::kGray8: px[0] = px[1] = px[2] = row[x]; break;
    }
}

uint32_t bytesPerPixel(PixelLayout l) noexcept {
    return l == PixelLayout::kRgb24 ? 3u : (l == PixelLayout::kYuyv ? 2u : 1u);
}

}  // namespace

Status Preprocess::init(const TensorInfo& input, float mean, float std) noexcept {
    if (input.shape.c != 3 || input.shape.w == 0 || input.shape.h == 0 ||
        input.shape.w > kMaxModelSide_px || input.shape.h > kMaxModelSide_px || !(std > 0.0f))
        return Status::kInvalid;
    m_shape = input.shape;
    for (int v = 0; v < 256; ++v) {
        const float real = (static_cast<float>(v) - mean) / std;
        const float q = std::nearbyint(real / input.scale) + static_cast<float>(input.zeroPoint);
        m_quant[v] = static_cast<int8_t>(q < -128.0f ? -128 : (q > 127.0f ? 127 : static_cast<int32_t>(q)));
    }
    return Status::kOk;
}

bool Preprocess::validate(const ImageView& f, const Roi& r, size_t outBytes) const noexcept {
    if (f.data == nullptr || f.width_px == 0 || f.height_px == 0 || m_shape.c != 3) return false;
    if (f.layout == PixelLayout::kYuyv && f.width_px % 2 != 0) return false;
    if (f.stride_bytes < f.width_px * bytesPerPixel(f.layout)) return false;
    if (r.x_px >= f.width_px || r.y_px >= f.height_px || r.width_px > f.width_px - r.x_px ||
        r.height_px > f.height_px - r.y_px || r.width_px > 65535 || r.height_px > 65535)
        return false;
    return outBytes == m_shape.elements();
}

// Half-pixel centres: source = (d + 0.5) * src / dst - 0.5, in 1/256 steps, clamped to edges.
void Preprocess::buildTaps(uint32_t src, uint32_t dst, uint16_t* i0, uint8_t* frac) const noexcept {
    for (uint32_t d = 0; d < dst; ++d) {
        const int64_t pos = ((2 * static_cast<int64_t>(d) + 1) * src * 256) / (2 * dst) - 128;
        const int64_t clamped = pos < 0 ? 0 : pos;
        int64_t base = clamped >> 8;
        int64_t f = clamped & 255;
        if (base >= static_cast<int64_t>(src) - 1) {
            base = static_cast<int64_t>(src) - 1;
            f = 0;
        }
        i0[d] = static_cast<uint16_t>(base);
        frac[d] = static_cast<uint8_t>(f);
    }
}

Status Preprocess::run(const ImageView& frame, const Roi& roiIn, common::Span<int8_t> out) noexcept {
    Roi roi = roiIn;
    if (roi.width_px == 0 || roi.height_px == 0) roi = Roi{0, 0, frame.width_px, frame.height_px};
    if (!validate(frame, roi, out.size())) return Status::kInvalid;
    m_roi = roi;
    buildTaps(roi.width_px, m_shape.w, m_x0, m_fx);
    buildTaps(roi.height_px, m_shape.h, m_y0, m_fy);
    resizeRgbLike(frame, out.data());
    return Status::kOk;
}

void Preprocess::resizeRgbLike(const ImageView& f, int8_t* out) const noexcept {
    const bool yuv = f.layout == PixelLayout::kYuyv;
    for (uint32_t oy = 0; oy < m_shape.h; ++oy) {
        const uint32_t y0 = m_roi.y_px + m_y0[oy];
        const uint32_t y1 = m_fy[oy] != 0 ? y0 + 1 : y0;
        const int32_t wy = m_fy[oy];
        const uint8_t* r0 = f.data + static_cast<size_t>(y0) * f.stride_bytes;
        const uint8_t* r1 = f.data + static_cast<size_t>(y1) * f.stride_bytes;
        for (uint32_t ox = 0; ox < m_shape.w; ++ox, out += 3) {
            const uint32_t x0 = m_roi.x_px + m_x0[ox];
            const uint32_t x1 = m_fx[ox] != 0 ? x0 + 1 : x0;
            const int32_t wx = m_fx[ox];
            int32_t p00[3], p01[3], p10[3], p11[3], v[3];
            fetch(f, r0, x0, p00);
            fetch(f, r0, x1, p01);
            fetch(f, r1, x0, p10);
            fetch(f, r1, x1, p11);
            for (int c = 0; c < 3; ++c) {
                const int32_t top = p00[c] * (256 - wx) + p01[c] * wx;
                const int32_t bottom = p10[c] * (256 - wx) + p11[c] * wx;
                v[c] = (top * (256 - wy) + bottom * wy + 32768) >> 16;
            }
            if (yuv) {
                const Rgb rgb = yuvToRgb(v[0], v[1], v[2]);
                v[0] = rgb.r;
                v[1] = rgb.g;
                v[2] = rgb.b;
            }
            for (int c = 0; c < 3; ++c) out[c] = m_quant[v[c]];
        }
    }
}

PixelBox Preprocess::toFrame(const Box& b) const noexcept {
    const float x = static_cast<float>(m_roi.x_px), y = static_cast<float>(m_roi.y_px);
    const float w = static_cast<float>(m_roi.width_px), h = static_cast<float>(m_roi.height_px);
    return PixelBox{x + b.xmin * w, y + b.ymin * h, x + b.xmax * w, y + b.ymax * h};
}

}  // namespace vision
