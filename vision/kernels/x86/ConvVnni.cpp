// SPDX-License-Identifier: MIT
// AVX-512 VNNI convolution, output channels in lanes: per block of 16 output channels the
// weights are repacked (on the stack, per call) as [k/4][16 channels][4] unsigned bytes w + 128,
// and each pixel's input bytes are broadcast 4 at a time as the signed operand of vpdpbusd
// (one instruction, memory broadcast included, per 64 MACs). The exact sum follows from
//   sum((q - zp) * w) = sum((w + 128) * q) - 128 * sum(q) - zp * sum(w),
// all int32 without overflow (the loader bounds the dot length). Requantisation reuses the
// AVX2 lane-wise twin of QuantMath.hpp. Built with -mavx512f -mavx512bw -mavx512vnni.
//
// GCC 12's AVX-512 headers trip -Wmaybe-uninitialized on their own _mm512_undefined
// placeholders (GCC bug 105593), so that warning is off for this file only.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <cstring>

#include "vision/kernels/Taps.hpp"
#include "vision/QuantMath.hpp"
#include "vision/kernels/Reference.hpp"
#include "vision/kernels/x86/RequantAvx2.hpp"
#include "vision/kernels/x86/X86Kernels.hpp"

namespace vision::kernels {
namespace {

constexpr uint32_t kPixels = 8;
constexpr uint32_t kLanes = 16;
constexpr uint32_t kMaxDot = 2048;    // longer dot products go to the AVX2 kernel
constexpr uint32_t kMaxGather = 1152;  // 3x3 x 128 channels gathered per pixel

int32_t sumBytes(const int8_t* q, uint32_t len) noexcept {
    const __m512i ones = _mm512_set1_epi8(1);
    __m512i acc = _mm512_setzero_si512();
    for (uint32_t i = 0; i < len; i += 64) {
        const uint32_t left = len - i;
        const __mmask64 m = left >= 64 ? ~__mmask64{0} : ((__mmask64{1} << left) - 1);
        acc = _mm512_dpbusd_epi32(acc, ones, _mm512_maskz_loadu_epi8(m, q + i));
    }
    return _mm512_reduce_add_epi32(acc);
}

// One block of 16 output channels as staged: int32 offset[16] (bias - zp * sum(w)), then
// unsigned bytes w + 128 as [k/4][16][4].
constexpr size_t kOffsetBytes = kLanes * sizeof(int32_t);
size_t blockBytes(uint32_t len) noexcept { return kOffsetBytes + size_t{(len + 3) / 4} * 64; }

void packBlock(const ConvArgs& a, uint32_t oc0, uint32_t len, uint8_t* dst) noexcept {
    const uint32_t outC = a.outShape.c;
    const uint32_t channels = outC - oc0 < kLanes ? outC - oc0 : kLanes;
    uint8_t* packed = dst + kOffsetBytes;
    std::memset(packed, 0, blockBytes(len) - kOffsetBytes);
    int32_t offset[kLanes];
    for (uint32_t o = 0; o < kLanes; ++o) {
        const uint32_t oc = oc0 + (o < channels ? o : channels - 1);
        const int8_t* w = a.weights + size_t{oc} * len;
        int32_t sum = 0;
        for (uint32_t k = 0; k < len; ++k) {
            packed[(k / 4) * 64 + o * 4 + k % 4] = static_cast<uint8_t>(w[k] + 128);
            sum += w[k];
        }
        offset[o] = a.bias[oc] - a.inZeroPoint * sum;
    }
    std::memcpy(dst, offset, sizeof offset);
}

struct BlockQuant {
    avx2::Requant low, high;
    uint32_t channels;
};

BlockQuant blockQuant(const ConvArgs& a, uint32_t oc0) noexcept {
    const uint32_t outC = a.outShape.c;
    BlockQuant q;
    q.channels = outC - oc0 < kLanes ? outC - oc0 : kLanes;
    alignas(32) int32_t mult[kLanes], shift[kLanes];
    for (uint32_t o = 0; o < kLanes; ++o) {
        const uint32_t oc = oc0 + (o < q.channels ? o : q.channels - 1);
        mult[o] = a.multiplier[oc];
        shift[o] = a.shift[oc];
    }
    const auto v = [](const int32_t* p) { return _mm256_load_si256(reinterpret_cast<const __m256i*>(p)); };
    q.low = avx2::makeRequant(v(mult), v(shift), a.outZeroPoint, a.actMin, a.actMax);
    q.high = avx2::makeRequant(v(mult + 8), v(shift + 8), a.outZeroPoint, a.actMin, a.actMax);
    return q;
}

int32_t load4(const int8_t* p, uint32_t available) noexcept {
    int32_t v = 0;
    std::memcpy(&v, p, available < 4 ? available : 4);
    return v;
}

// Eight pixels (patch starts) through one block; writes count <= 8 pixels' channels.
void runPixels(const uint8_t* block, const BlockQuant& b, const int8_t* const* patch,
               uint32_t count, uint32_t len, int8_t* out, uint32_t outC) noexcept {
    const __m512i offset = _mm512_loadu_si512(block);
    const uint8_t* packed = block + kOffsetBytes;
    __m512i acc[kPixels];
    for (uint32_t p = 0; p < kPixels; ++p)
        acc[p] = _mm512_sub_epi32(offset, _mm512_set1_epi32(128 * sumBytes(patch[p], len)));
    const uint32_t full = len / 4;
    for (uint32_t g = 0; g < full; ++g) {
        const __m512i w = _mm512_loadu_si512(packed + size_t{g} * 64);
        for (uint32_t p = 0; p < kPixels; ++p) {
            int32_t x;
            std::memcpy(&x, patch[p] + 4 * g, 4);
            acc[p] = _mm512_dpbusd_epi32(acc[p], w, _mm512_set1_epi32(x));
        }
    }
    if (full * 4 < len) {
        const __m512i w = _mm512_loadu_si512(packed + size_t{full} * 64);
        for (uint32_t p = 0; p < kPixels; ++p)
            acc[p] = _mm512_dpbusd_epi32(acc[p], w, _mm512_set1_epi32(load4(patch[p] + 4 * full, len - 4 * full)));
    }
    for (uint32_t p = 0; p < count; ++p) {
        const __m128i lo = avx2::packToInt8(avx2::requantize(_mm512_castsi512_si256(acc[p]), b.low));
        const __m128i hi = avx2::packToInt8(avx2::requantize(_mm512_extracti64x4_epi64(acc[p], 1), b.high));
        alignas(16) int8_t bytes[16];
        _mm_store_si128(reinterpret_cast<__m128i*>(bytes), _mm_unpacklo_epi64(lo, hi));
        std::memcpy(out + size_t{p} * outC, bytes, b.channels);
    }
}

}  // namespace

size_t convPackedBytesVnni(const ConvArgs& a) noexcept {
    const uint32_t len = uint32_t{a.kernel} * a.kernel * a.inShape.c;
    if (len > kMaxDot || (a.kernel != 1 && len > kMaxGather)) return convPackedBytesAvx2(a);
    return size_t{(a.outShape.c + kLanes - 1u) / kLanes} * blockBytes(len);
}

void convPackVnni(const ConvArgs& a, uint8_t* dst) noexcept {
    const uint32_t len = uint32_t{a.kernel} * a.kernel * a.inShape.c;
    if (len > kMaxDot || (a.kernel != 1 && len > kMaxGather)) return convPackAvx2(a, dst);
    for (uint32_t oc = 0; oc < a.outShape.c; oc += kLanes, dst += blockBytes(len))
        packBlock(a, oc, len, dst);
}

void convVnni(const ConvArgs& a, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    const uint32_t k = a.kernel, inC = a.inShape.c, outW = a.outShape.w, outC = a.outShape.c;
    const uint32_t len = k * k * inC;
    if (len > kMaxDot || (k != 1 && len > kMaxGather)) {
        convAvx2(a, rowBegin, rowEnd);  // packed (if at all) by convPackAvx2, see above
        return;
    }
    alignas(64) int8_t scratch[kPixels][kMaxGather];
    alignas(64) uint8_t stage[kOffsetBytes + kMaxDot / 4 * 64];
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
            const int8_t* patch[kPixels];
            for (uint32_t j = 0; j < kPixels; ++j) {
                const uint32_t p = pix + (j < count ? j : count - 1);  // repeat the last pixel
                const uint32_t oy = p / outW, ox = p % outW;
                if (k == 1) {
                    patch[j] = a.input + (size_t{oy} * a.stride * a.inShape.w + size_t{ox} * a.stride) * inC;
                } else {
                    gatherPatch(a, oy, ox, scratch[j]);
                    patch[j] = scratch[j];
                }
            }
            runPixels(block, q, patch, count, len, a.output + size_t{pix} * outC + oc, outC);
        }
    }
}

const KernelSet& vnniKernels() noexcept {
    static constexpr KernelSet kSet{"avx512-vnni", convVnni, depthwiseAvx2, addAvx2,
                                    convPackedBytesVnni, convPackVnni};
    return kSet;
}

}  // namespace vision::kernels
