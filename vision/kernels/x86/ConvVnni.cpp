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

void gatherPatch(const ConvArgs& a, uint32_t oy, uint32_t ox, int8_t* dst) noexcept {
    const int32_t k = a.kernel, inC = a.inShape.c;
    const int32_t y0 = static_cast<int32_t>(oy) * a.stride - a.padTop;
    const int32_t x0 = static_cast<int32_t>(ox) * a.stride - a.padLeft;
    for (int32_t ky = 0; ky < k; ++ky) {
        for (int32_t kx = 0; kx < k; ++kx, dst += inC) {
            const int32_t y = y0 + ky, x = x0 + kx;
            if (y < 0 || y >= a.inShape.h || x < 0 || x >= a.inShape.w) {
                std::memset(dst, a.inZeroPoint, static_cast<size_t>(inC));
                continue;
            }
            std::memcpy(dst, a.input + static_cast<size_t>((y * a.inShape.w + x) * inC),
                        static_cast<size_t>(inC));
        }
    }
}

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

// One block of up to 16 output channels, ready for the pixel loop.
struct Block {
    alignas(64) uint8_t packed[kMaxDot / 4 * 64];
    int32_t offset[kLanes];  // bias - zp * sum(w), per channel
    avx2::Requant low, high;
    uint32_t channels;
};

void packBlock(const ConvArgs& a, uint32_t oc0, uint32_t len, Block& b) noexcept {
    const uint32_t outC = a.outShape.c;
    b.channels = outC - oc0 < kLanes ? outC - oc0 : kLanes;
    const uint32_t groups = (len + 3) / 4;
    std::memset(b.packed, 0, size_t{groups} * 64);
    alignas(32) int32_t mult[kLanes], shift[kLanes];
    for (uint32_t o = 0; o < kLanes; ++o) {
        const uint32_t oc = oc0 + (o < b.channels ? o : b.channels - 1);
        const int8_t* w = a.weights + size_t{oc} * len;
        int32_t sum = 0;
        for (uint32_t k = 0; k < len; ++k) {
            b.packed[(k / 4) * 64 + o * 4 + k % 4] = static_cast<uint8_t>(w[k] + 128);
            sum += w[k];
        }
        b.offset[o] = a.bias[oc] - a.inZeroPoint * sum;
        mult[o] = a.multiplier[oc];
        shift[o] = a.shift[oc];
    }
    const auto v = [](const int32_t* p) { return _mm256_load_si256(reinterpret_cast<const __m256i*>(p)); };
    b.low = avx2::makeRequant(v(mult), v(shift), a.outZeroPoint, a.actMin, a.actMax);
    b.high = avx2::makeRequant(v(mult + 8), v(shift + 8), a.outZeroPoint, a.actMin, a.actMax);
}

int32_t load4(const int8_t* p, uint32_t available) noexcept {
    int32_t v = 0;
    std::memcpy(&v, p, available < 4 ? available : 4);
    return v;
}

// Eight pixels (patch starts) through one block; writes count <= 8 pixels' channels.
void runPixels(const Block& b, const int8_t* const* patch, uint32_t count, uint32_t len,
               int8_t* out, uint32_t outC) noexcept {
    const __m512i offset = _mm512_loadu_si512(b.offset);
    __m512i acc[kPixels];
    for (uint32_t p = 0; p < kPixels; ++p)
        acc[p] = _mm512_sub_epi32(offset, _mm512_set1_epi32(128 * sumBytes(patch[p], len)));
    const uint32_t full = len / 4;
    for (uint32_t g = 0; g < full; ++g) {
        const __m512i w = _mm512_load_si512(b.packed + size_t{g} * 64);
        for (uint32_t p = 0; p < kPixels; ++p) {
            int32_t x;
            std::memcpy(&x, patch[p] + 4 * g, 4);
            acc[p] = _mm512_dpbusd_epi32(acc[p], w, _mm512_set1_epi32(x));
        }
    }
    if (full * 4 < len) {
        const __m512i w = _mm512_load_si512(b.packed + size_t{full} * 64);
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

void convVnni(const ConvArgs& a, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    const uint32_t k = a.kernel, inC = a.inShape.c, outW = a.outShape.w, outC = a.outShape.c;
    const uint32_t len = k * k * inC;
    if (len > kMaxDot || (k != 1 && len > kMaxGather)) {
        convAvx2(a, rowBegin, rowEnd);
        return;
    }
    alignas(64) int8_t scratch[kPixels][kMaxGather];
    Block block;
    const uint32_t first = rowBegin * outW, last = rowEnd * outW;
    for (uint32_t oc = 0; oc < outC; oc += kLanes) {
        packBlock(a, oc, len, block);
        for (uint32_t pix = first; pix < last; pix += kPixels) {
            const uint32_t count = last - pix < kPixels ? last - pix : kPixels;
            const int8_t* patch[kPixels];
            for (uint32_t j = 0; j < kPixels; ++j) {
                const uint32_t q = pix + (j < count ? j : count - 1);  // repeat the last pixel
                const uint32_t oy = q / outW, ox = q % outW;
                if (k == 1) {
                    patch[j] = a.input + (size_t{oy} * a.stride * a.inShape.w + size_t{ox} * a.stride) * inC;
                } else {
                    gatherPatch(a, oy, ox, scratch[j]);
                    patch[j] = scratch[j];
                }
            }
            runPixels(block, patch, count, len, a.output + size_t{pix} * outC + oc, outC);
        }
    }
}

const KernelSet& vnniKernels() noexcept {
    static constexpr KernelSet kSet{"avx512-vnni", convVnni, depthwiseAvx2, addAvx2};
    return kSet;
}

}  // namespace vision::kernels
