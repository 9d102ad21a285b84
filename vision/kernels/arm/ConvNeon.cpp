// SPDX-License-Identifier: MIT
// NEON convolution for long dot products (those ConvLanesNeon.cpp cannot stage on its stack):
// 4 output pixels x 2 output channels per step, inputs minus zero point and
// weights widened to int16 and multiply-accumulated into int32 (vmlal), exact, then the
// lane-wise requantisation of RequantNeon.hpp. Same structure as the AVX2 file.
#include <cstring>

#include "vision/kernels/Taps.hpp"
#include "vision/QuantMath.hpp"
#include "vision/kernels/Reference.hpp"
#include "vision/kernels/arm/NeonKernels.hpp"
#include "vision/kernels/arm/RequantNeon.hpp"

namespace vision::kernels {
namespace {

constexpr uint32_t kPixels = 4;
constexpr uint32_t kMaxPatch = 2304;  // 3x3 x 256 channels; longer patches use the reference
constexpr uint32_t kBlockPairs = 32;

struct Patches {
    const int8_t* row[kPixels];
};

int32x2_t sumPair(int32x4_t a, int32x4_t b) noexcept {
    return vpadd_s32(vadd_s32(vget_low_s32(a), vget_high_s32(a)),
                     vadd_s32(vget_low_s32(b), vget_high_s32(b)));
}

// Dot products of 4 patches with 2 weight rows; out[0] = [p0o0 p0o1 p1o0 p1o1], out[1] = p2, p3.
void dot4x2(const Patches& p, const int8_t* w0, const int8_t* w1, uint32_t len,
            int32_t zeroPoint, int32x4_t* out) noexcept {
    // Unrolled so that the accumulators live in registers (see ConvLanesNeon.cpp).
    int32x4_t acc[8];
#pragma GCC unroll 8
    for (auto& v : acc) v = vdupq_n_s32(0);
    const int16x8_t zp = vdupq_n_s16(static_cast<int16_t>(zeroPoint));
    uint32_t i = 0;
    for (; i + 8 <= len; i += 8) {
        const int16x8_t b0 = vmovl_s8(vld1_s8(w0 + i));
        const int16x8_t b1 = vmovl_s8(vld1_s8(w1 + i));
#pragma GCC unroll 4
        for (uint32_t k = 0; k < kPixels; ++k) {
            const int16x8_t x = vsubq_s16(vmovl_s8(vld1_s8(p.row[k] + i)), zp);
            acc[2 * k] = vmlal_s16(acc[2 * k], vget_low_s16(x), vget_low_s16(b0));
            acc[2 * k] = vmlal_s16(acc[2 * k], vget_high_s16(x), vget_high_s16(b0));
            acc[2 * k + 1] = vmlal_s16(acc[2 * k + 1], vget_low_s16(x), vget_low_s16(b1));
            acc[2 * k + 1] = vmlal_s16(acc[2 * k + 1], vget_high_s16(x), vget_high_s16(b1));
        }
    }
    int32_t tail[8] = {};
    for (uint32_t k = 0; k < kPixels; ++k) {
        for (uint32_t j = i; j < len; ++j) {
            const int32_t x = p.row[k][j] - zeroPoint;
            tail[2 * k] += x * w0[j];
            tail[2 * k + 1] += x * w1[j];
        }
    }
    out[0] = vaddq_s32(vcombine_s32(sumPair(acc[0], acc[1]), sumPair(acc[2], acc[3])), vld1q_s32(tail));
    out[1] = vaddq_s32(vcombine_s32(sumPair(acc[4], acc[5]), sumPair(acc[6], acc[7])), vld1q_s32(tail + 4));
}

struct PairQuant {
    int32x4_t bias;
    neon::Requant requant;
};

int32x4_t pairOf(const int32_t* v, uint32_t oc, uint32_t oc1) noexcept {
    const int32_t lanes[4] = {v[oc], v[oc1], v[oc], v[oc1]};
    return vld1q_s32(lanes);
}

PairQuant pairQuant(const ConvArgs& a, uint32_t oc, uint32_t oc1) noexcept {
    return PairQuant{pairOf(a.bias, oc, oc1),
                     neon::makeRequant(pairOf(a.multiplier, oc, oc1), pairOf(a.shift, oc, oc1),
                                       a.outZeroPoint, a.actMin, a.actMax)};
}

void patchesFor(const ConvArgs& a, uint32_t pix, uint32_t count, int8_t (*scratch)[kMaxPatch],
                Patches& p) noexcept {
    const uint32_t outW = a.outShape.w, inC = a.inShape.c;
    for (uint32_t j = 0; j < kPixels; ++j) {
        const uint32_t q = pix + (j < count ? j : count - 1);  // repeat the last pixel
        const uint32_t oy = q / outW, ox = q % outW;
        if (a.kernel == 1) {
            const size_t y = size_t{oy} * a.stride, x = size_t{ox} * a.stride;
            p.row[j] = a.input + (y * a.inShape.w + x) * inC;
        } else {
            gatherPatch(a, oy, ox, scratch[j]);
            p.row[j] = scratch[j];
        }
    }
}

}  // namespace

void convNeonLong(const ConvArgs& a, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    const uint32_t k = a.kernel, outW = a.outShape.w, outC = a.outShape.c;
    const uint32_t len = k * k * a.inShape.c;
    if (k != 1 && len > kMaxPatch) {
        convReference(a, rowBegin, rowEnd);
        return;
    }
    static_assert(kMaxPatch % 8 == 0, "patch rows stay 8-aligned");
    int8_t scratch[kPixels][kMaxPatch];
    PairQuant quants[kBlockPairs];
    const uint32_t first = rowBegin * outW, last = rowEnd * outW;
    for (uint32_t block = 0; block < outC; block += 2 * kBlockPairs) {
        const uint32_t blockEnd = block + 2 * kBlockPairs < outC ? block + 2 * kBlockPairs : outC;
        for (uint32_t oc = block; oc < blockEnd; oc += 2)
            quants[(oc - block) / 2] = pairQuant(a, oc, oc + 1 < outC ? oc + 1 : oc);
        for (uint32_t pix = first; pix < last; pix += kPixels) {
            const uint32_t count = last - pix < kPixels ? last - pix : kPixels;
            Patches p;
            patchesFor(a, pix, count, scratch, p);
            int8_t* out = a.output + static_cast<size_t>(pix) * outC;
            for (uint32_t oc = block; oc < blockEnd; oc += 2) {
                const uint32_t oc1 = oc + 1 < outC ? oc + 1 : oc;
                const PairQuant& q = quants[(oc - block) / 2];
                int32x4_t acc[2];
                dot4x2(p, a.weights + static_cast<size_t>(oc) * len,
                       a.weights + static_cast<size_t>(oc1) * len, len, a.inZeroPoint, acc);
                int8_t bytes[8];
                vst1_s8(bytes, neon::packToInt8(
                                   neon::requantize(vaddq_s32(acc[0], q.bias), q.requant),
                                   neon::requantize(vaddq_s32(acc[1], q.bias), q.requant)));
                for (uint32_t j = 0; j < count; ++j) {
                    out[j * outC + oc] = bytes[2 * j];
                    if (oc1 != oc) out[j * outC + oc1] = bytes[2 * j + 1];
                }
            }
        }
    }
}

}  // namespace vision::kernels
