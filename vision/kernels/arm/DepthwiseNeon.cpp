// SPDX-License-Identifier: MIT
// NEON depthwise convolution (8 channels per step; int16 products are exact) and add
// (8 elements per step); tails use the scalar formulas.
#include "vision/kernels/Taps.hpp"
#include "vision/QuantMath.hpp"
#include "vision/kernels/Reference.hpp"
#include "vision/kernels/arm/NeonKernels.hpp"
#include "vision/kernels/arm/RequantNeon.hpp"

namespace vision::kernels {
namespace {

void depthwise8(const ConvArgs& a, int32_t y0, int32_t x0, uint32_t ch, int8_t* out) noexcept {
    const int32_t k = a.kernel, c = a.inShape.c;
    const int16x8_t zp = vdupq_n_s16(static_cast<int16_t>(a.inZeroPoint));
    int32x4_t lo = vld1q_s32(a.bias + ch), hi = vld1q_s32(a.bias + ch + 4);
    for (int32_t ky = 0; ky < k; ++ky) {
        const int32_t y = y0 + ky;
        if (y < 0 || y >= a.inShape.h) continue;
        for (int32_t kx = 0; kx < k; ++kx) {
            const int32_t x = x0 + kx;
            if (x < 0 || x >= a.inShape.w) continue;
            const int16x8_t q = vsubq_s16(
                vmovl_s8(vld1_s8(a.input + static_cast<size_t>((y * a.inShape.w + x) * c) + ch)), zp);
            const int16x8_t w = vmovl_s8(vld1_s8(a.weights + static_cast<size_t>((ky * k + kx) * c) + ch));
            lo = vmlal_s16(lo, vget_low_s16(q), vget_low_s16(w));
            hi = vmlal_s16(hi, vget_high_s16(q), vget_high_s16(w));
        }
    }
    const neon::Requant q0 = neon::makeRequant(vld1q_s32(a.multiplier + ch), vld1q_s32(a.shift + ch),
                                               a.outZeroPoint, a.actMin, a.actMax);
    const neon::Requant q1 = neon::makeRequant(vld1q_s32(a.multiplier + ch + 4),
                                               vld1q_s32(a.shift + ch + 4), a.outZeroPoint,
                                               a.actMin, a.actMax);
    vst1_s8(out, neon::packToInt8(neon::requantize(lo, q0), neon::requantize(hi, q1)));
}

// 3x3 fast path for one block of 8 channels: weights widened and requantisation built once per
// block; pixels whose window lies inside the input skip the bounds checks and, the zero point
// folded into the bias (foldZeroPoint), multiply raw inputs.
struct Block3x3 {
    int16x8_t w[9];
    int32x4_t biasLo, biasHi;
    neon::Requant q0, q1;
};

Block3x3 block3x3(const ConvArgs& a, uint32_t ch) noexcept {
    Block3x3 b;
    const uint32_t c = a.inShape.c;
    for (uint32_t t = 0; t < 9; ++t) b.w[t] = vmovl_s8(vld1_s8(a.weights + size_t{t} * c + ch));
    int32_t folded[8];
    foldZeroPoint(a, ch, 8, folded);
    b.biasLo = vld1q_s32(folded);
    b.biasHi = vld1q_s32(folded + 4);
    b.q0 = neon::makeRequant(vld1q_s32(a.multiplier + ch), vld1q_s32(a.shift + ch),
                             a.outZeroPoint, a.actMin, a.actMax);
    b.q1 = neon::makeRequant(vld1q_s32(a.multiplier + ch + 4), vld1q_s32(a.shift + ch + 4),
                             a.outZeroPoint, a.actMin, a.actMax);
    return b;
}

void interior3x3(const Block3x3& b, const int8_t* in, size_t rowBytes, size_t c, int8_t* out) noexcept {
    int32x4_t lo = b.biasLo, hi = b.biasHi;
    for (uint32_t ky = 0; ky < 3; ++ky) {
        for (uint32_t kx = 0; kx < 3; ++kx) {
            const int16x8_t q = vmovl_s8(vld1_s8(in + ky * rowBytes + kx * c));
            const int16x8_t w = b.w[ky * 3 + kx];
            lo = vmlal_s16(lo, vget_low_s16(q), vget_low_s16(w));
            hi = vmlal_s16(hi, vget_high_s16(q), vget_high_s16(w));
        }
    }
    vst1_s8(out, neon::packToInt8(neon::requantize(lo, b.q0), neon::requantize(hi, b.q1)));
}

void depthwise3x3(const ConvArgs& a, uint32_t rowBegin, uint32_t rowEnd, uint32_t blocks) noexcept {
    const uint32_t outW = a.outShape.w, c = a.outShape.c;
    const int32_t inH = a.inShape.h, inW = a.inShape.w;
    const size_t rowBytes = size_t{a.inShape.w} * c;
    for (uint32_t blk = 0; blk < blocks; ++blk) {
        const uint32_t ch = blk * 8;
        const Block3x3 b = block3x3(a, ch);
        for (uint32_t oy = rowBegin; oy < rowEnd; ++oy) {
            const int32_t y0 = static_cast<int32_t>(oy) * a.stride - a.padTop;
            for (uint32_t ox = 0; ox < outW; ++ox) {
                const int32_t x0 = static_cast<int32_t>(ox) * a.stride - a.padLeft;
                int8_t* out = a.output + (size_t{oy} * outW + ox) * c + ch;
                if (y0 >= 0 && y0 + 2 < inH && x0 >= 0 && x0 + 2 < inW)
                    interior3x3(b, a.input + static_cast<size_t>(y0) * rowBytes + static_cast<size_t>(x0) * c + ch,
                                rowBytes, c, out);
                else
                    depthwise8(a, y0, x0, ch, out);
            }
        }
    }
}

}  // namespace

void depthwiseNeon(const ConvArgs& a, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    if (a.kernel == 3 && a.outShape.c % 8 == 0) {
        depthwise3x3(a, rowBegin, rowEnd, a.outShape.c / 8u);
        return;
    }
    const uint32_t outW = a.outShape.w, c = a.outShape.c;
    for (uint32_t oy = rowBegin; oy < rowEnd; ++oy) {
        for (uint32_t ox = 0; ox < outW; ++ox) {
            const int32_t y0 = static_cast<int32_t>(oy) * a.stride - a.padTop;
            const int32_t x0 = static_cast<int32_t>(ox) * a.stride - a.padLeft;
            int8_t* out = a.output + (static_cast<size_t>(oy) * outW + ox) * c;
            uint32_t ch = 0;
            for (; ch + 8 <= c; ch += 8) depthwise8(a, y0, x0, ch, out + ch);
            for (; ch < c; ++ch)
                out[ch] = requantize(scalarDepthwise(a, y0, x0, ch), a.multiplier[ch], a.shift[ch],
                                     a.outZeroPoint, a.actMin, a.actMax);
        }
    }
}

void addNeon(const AddArgs& a, size_t begin, size_t end) noexcept {
    const int32x4_t zp1 = vdupq_n_s32(a.input1ZeroPoint), zp2 = vdupq_n_s32(a.input2ZeroPoint);
    const int32x4_t left = vdupq_n_s32(a.leftShift);
    const neon::Requant q1 = neon::makeRequant(vdupq_n_s32(a.multiplier1), vdupq_n_s32(a.shift1),
                                               0, INT32_MIN, INT32_MAX);
    const neon::Requant q2 = neon::makeRequant(vdupq_n_s32(a.multiplier2), vdupq_n_s32(a.shift2),
                                               0, INT32_MIN, INT32_MAX);
    const neon::Requant qo = neon::makeRequant(vdupq_n_s32(a.outMultiplier),
                                               vdupq_n_s32(a.outShift), a.outZeroPoint, a.actMin,
                                               a.actMax);
    size_t i = begin;
    for (; i + 8 <= end; i += 8) {
        const int16x8_t x1 = vmovl_s8(vld1_s8(a.input1 + i)), x2 = vmovl_s8(vld1_s8(a.input2 + i));
        int32x4_t s[2];
        for (int h = 0; h < 2; ++h) {
            const int16x4_t p1 = h == 0 ? vget_low_s16(x1) : vget_high_s16(x1);
            const int16x4_t p2 = h == 0 ? vget_low_s16(x2) : vget_high_s16(x2);
            const int32x4_t v1 = vshlq_s32(vsubq_s32(vmovl_s16(p1), zp1), left);
            const int32x4_t v2 = vshlq_s32(vsubq_s32(vmovl_s16(p2), zp2), left);
            s[h] = neon::requantize(vaddq_s32(neon::requantize(v1, q1), neon::requantize(v2, q2)), qo);
        }
        vst1_s8(a.output + i, neon::packToInt8(s[0], s[1]));
    }
    if (i < end) addReference(a, i, end);
}

const KernelSet& neonKernels() noexcept {
    static constexpr KernelSet kSet{"neon", convNeon, depthwiseNeon, addNeon, convPackedBytesNeon,
                                    convPackNeon};
    return kSet;
}

}  // namespace vision::kernels
