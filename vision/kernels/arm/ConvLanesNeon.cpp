// SPDX-License-Identifier: MIT
// NEON convolution with output channels in lanes: per block of 8 output channels the weights
// are repacked (once at init, or per call on the stack) as int16 [k][8]; each pixel's patch is
// widened to int16 once and its inputs are multiply-accumulated by lane (vmlal_lane_s16) into
// 8 channel lanes, so no horizontal sums are needed. Exact integer arithmetic:
//   sum((q - zp) * w) = sum(q * w) - zp * sum(w).
#include <cstring>

#include "vision/QuantMath.hpp"
#include "vision/kernels/arm/NeonKernels.hpp"
#include "vision/kernels/arm/RequantNeon.hpp"

namespace vision::kernels {
namespace {

constexpr uint32_t kPixels = 4;
constexpr uint32_t kLanes = 8;
constexpr uint32_t kMaxDot = 1024;  // 1024 x 8 x int16 = 16 KB of stage
constexpr size_t kOffsetBytes = kLanes * sizeof(int32_t);

uint32_t rounded(uint32_t len) noexcept { return (len + 3u) & ~3u; }
size_t blockBytes(uint32_t len) noexcept { return kOffsetBytes + size_t{rounded(len)} * kLanes * 2; }

// int32 offset[8] (bias - zp * sum(w)), then int16 weights [rounded(len)][8], zero-padded.
void packBlock(const ConvArgs& a, uint32_t oc0, uint32_t len, uint8_t* dst) noexcept {
    const uint32_t outC = a.outShape.c;
    const uint32_t channels = outC - oc0 < kLanes ? outC - oc0 : kLanes;
    int16_t packed[kLanes];
    int32_t offset[kLanes];
    uint8_t* out = dst + kOffsetBytes;
    std::memset(out, 0, blockBytes(len) - kOffsetBytes);
    for (uint32_t o = 0; o < kLanes; ++o) offset[o] = 0;
    for (uint32_t k = 0; k < len; ++k) {
        for (uint32_t o = 0; o < kLanes; ++o) {
            const uint32_t oc = oc0 + (o < channels ? o : channels - 1);
            packed[o] = a.weights[size_t{oc} * len + k];
            offset[o] += packed[o];
        }
        std::memcpy(out + size_t{k} * kLanes * 2, packed, sizeof packed);
    }
    for (uint32_t o = 0; o < kLanes; ++o) {
        const uint32_t oc = oc0 + (o < channels ? o : channels - 1);
        offset[o] = a.bias[oc] - a.inZeroPoint * offset[o];
    }
    std::memcpy(dst, offset, sizeof offset);
}

void widenPatch(const ConvArgs& a, uint32_t oy, uint32_t ox, uint32_t len, int16_t* dst) noexcept {
    const int32_t k = a.kernel, inC = a.inShape.c;
    const int32_t y0 = static_cast<int32_t>(oy) * a.stride - a.padTop;
    const int32_t x0 = static_cast<int32_t>(ox) * a.stride - a.padLeft;
    int16_t* p = dst;
    for (int32_t ky = 0; ky < k; ++ky) {
        for (int32_t kx = 0; kx < k; ++kx, p += inC) {
            const int32_t y = y0 + ky, x = x0 + kx;
            const bool inside = y >= 0 && y < a.inShape.h && x >= 0 && x < a.inShape.w;
            const int8_t* src = a.input + (inside ? static_cast<size_t>((y * a.inShape.w + x) * inC) : 0);
            int32_t c = 0;
            if (inside) {
                for (; c + 8 <= inC; c += 8) vst1q_s16(p + c, vmovl_s8(vld1_s8(src + c)));
                for (; c < inC; ++c) p[c] = src[c];
            } else {
                for (; c < inC; ++c) p[c] = static_cast<int16_t>(a.inZeroPoint);
            }
        }
    }
    for (uint32_t i = len; i < rounded(len); ++i) dst[i] = 0;
}

struct BlockQuant {
    neon::Requant low, high;
    uint32_t channels;
};

BlockQuant blockQuant(const ConvArgs& a, uint32_t oc0) noexcept {
    const uint32_t outC = a.outShape.c;
    BlockQuant q;
    q.channels = outC - oc0 < kLanes ? outC - oc0 : kLanes;
    int32_t mult[kLanes], shift[kLanes];
    for (uint32_t o = 0; o < kLanes; ++o) {
        const uint32_t oc = oc0 + (o < q.channels ? o : q.channels - 1);
        mult[o] = a.multiplier[oc];
        shift[o] = a.shift[oc];
    }
    q.low = neon::makeRequant(vld1q_s32(mult), vld1q_s32(shift), a.outZeroPoint, a.actMin, a.actMax);
    q.high = neon::makeRequant(vld1q_s32(mult + 4), vld1q_s32(shift + 4), a.outZeroPoint,
                               a.actMin, a.actMax);
    return q;
}

// Input k + J of every pixel times the 8 channels' weights; J must be a constant for the lane.
// The accumulators are named values, not an array: with arrays GCC kept them on the stack
// (aarch64: loads and stores around every vmlal; armhf: stores every iteration).
template <int J>
void mlaLane(const int16_t* weights, uint32_t k, int16x4_t x0, int16x4_t x1, int16x4_t x2, int16x4_t x3,
             int32x4_t& l0, int32x4_t& l1, int32x4_t& l2, int32x4_t& l3,
             int32x4_t& h0, int32x4_t& h1, int32x4_t& h2, int32x4_t& h3) noexcept {
    const int16x8_t w = vld1q_s16(weights + (size_t{k} + J) * kLanes);
    l0 = vmlal_lane_s16(l0, vget_low_s16(w), x0, J);
    h0 = vmlal_lane_s16(h0, vget_high_s16(w), x0, J);
    l1 = vmlal_lane_s16(l1, vget_low_s16(w), x1, J);
    h1 = vmlal_lane_s16(h1, vget_high_s16(w), x1, J);
    l2 = vmlal_lane_s16(l2, vget_low_s16(w), x2, J);
    h2 = vmlal_lane_s16(h2, vget_high_s16(w), x2, J);
    l3 = vmlal_lane_s16(l3, vget_low_s16(w), x3, J);
    h3 = vmlal_lane_s16(h3, vget_high_s16(w), x3, J);
}

void runPixels(const uint8_t* block, const BlockQuant& q, const int16_t (*patch)[kMaxDot + 4],
               uint32_t count, uint32_t len, int8_t* out, uint32_t outC) noexcept {
    int32_t offset[kLanes];
    std::memcpy(offset, block, sizeof offset);
    const int16_t* weights = reinterpret_cast<const int16_t*>(block + kOffsetBytes);
    int32x4_t l0 = vld1q_s32(offset), l1 = l0, l2 = l0, l3 = l0;
    int32x4_t h0 = vld1q_s32(offset + 4), h1 = h0, h2 = h0, h3 = h0;
    for (uint32_t k = 0; k < rounded(len); k += 4) {
        const int16x4_t x0 = vld1_s16(patch[0] + k), x1 = vld1_s16(patch[1] + k);
        const int16x4_t x2 = vld1_s16(patch[2] + k), x3 = vld1_s16(patch[3] + k);
        mlaLane<0>(weights, k, x0, x1, x2, x3, l0, l1, l2, l3, h0, h1, h2, h3);
        mlaLane<1>(weights, k, x0, x1, x2, x3, l0, l1, l2, l3, h0, h1, h2, h3);
        mlaLane<2>(weights, k, x0, x1, x2, x3, l0, l1, l2, l3, h0, h1, h2, h3);
        mlaLane<3>(weights, k, x0, x1, x2, x3, l0, l1, l2, l3, h0, h1, h2, h3);
    }
    const int32x4_t lo[kPixels] = {l0, l1, l2, l3}, hi[kPixels] = {h0, h1, h2, h3};
    for (uint32_t p = 0; p < count; ++p) {
        const int8x8_t bytes = neon::packToInt8(neon::requantize(lo[p], q.low), neon::requantize(hi[p], q.high));
        if (q.channels == kLanes) {  // a whole block: one store, not a library memcpy
            vst1_s8(out + size_t{p} * outC, bytes);
            continue;
        }
        int8_t staged[kLanes];
        vst1_s8(staged, bytes);
        std::memcpy(out + size_t{p} * outC, staged, q.channels);
    }
}

}  // namespace

size_t convPackedBytesNeon(const ConvArgs& a) noexcept {
    const uint32_t len = uint32_t{a.kernel} * a.kernel * a.inShape.c;
    if (len > kMaxDot) return 0;
    return size_t{(a.outShape.c + kLanes - 1u) / kLanes} * blockBytes(len);
}

void convPackNeon(const ConvArgs& a, uint8_t* dst) noexcept {
    const uint32_t len = uint32_t{a.kernel} * a.kernel * a.inShape.c;
    if (len > kMaxDot) return;  // convNeonLong uses the weights as they are
    for (uint32_t oc = 0; oc < a.outShape.c; oc += kLanes, dst += blockBytes(len))
        packBlock(a, oc, len, dst);
}

void convNeon(const ConvArgs& a, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    const uint32_t outW = a.outShape.w, outC = a.outShape.c;
    const uint32_t len = uint32_t{a.kernel} * a.kernel * a.inShape.c;
    if (len > kMaxDot) {
        convNeonLong(a, rowBegin, rowEnd);
        return;
    }
    alignas(16) int16_t patch[kPixels][kMaxDot + 4];
    alignas(16) uint8_t stage[kOffsetBytes + kMaxDot * kLanes * 2];
    const uint32_t first = rowBegin * outW, last = rowEnd * outW;
    for (uint32_t oc = 0; oc < outC; oc += kLanes) {
        const uint8_t* block = stage;
        if (a.packed != nullptr)
            block = a.packed + size_t{oc / kLanes} * blockBytes(len);
        else
            packBlock(a, oc, len, stage);
        const BlockQuant q = blockQuant(a, oc);
        for (uint32_t pix = first; pix < last; pix += kPixels) {
            const uint32_t count = last - pix < kPixels ? last - pix : kPixels;
            for (uint32_t j = 0; j < kPixels; ++j) {
                const uint32_t p = pix + (j < count ? j : count - 1);  // repeat the last pixel
                widenPatch(a, p / outW, p % outW, len, patch[j]);
            }
            runPixels(block, q, patch, count, len, a.output + size_t{pix} * outC + oc, outC);
        }
    }
}

}  // namespace vision::kernels
