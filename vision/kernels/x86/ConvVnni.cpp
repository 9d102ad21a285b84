// SPDX-License-Identifier: MIT
// AVX-512 VNNI convolution: 4 output pixels x 4 output channels per step, 64 input bytes per
// vpdpbusd. vpdpbusd multiplies unsigned by signed bytes, so inputs are biased by 128
// (q ^ 0x80 = q + 128) and the exact sum is recovered as
//   sum((q - zp) * w) = sum((q + 128) * w) - (128 + zp) * sum(w),
// all in int32 without overflow (the loader bounds the dot length). Requantisation reuses the
// AVX2 lane-wise twin of QuantMath.hpp. Built with -mavx512f -mavx512bw -mavx512vnni.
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

constexpr uint32_t kPixels = 4;
constexpr uint32_t kChannels = 4;
constexpr uint32_t kMaxPatch = 2304;
constexpr uint32_t kBlockQuads = 16;  // 64 output channels per block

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

__mmask64 tailMask(uint32_t remaining) noexcept {
    return remaining >= 64 ? ~__mmask64{0} : ((__mmask64{1} << remaining) - 1);
}

int32_t sumWeights(const int8_t* w, uint32_t len) noexcept {
    const __m512i ones = _mm512_set1_epi8(1);
    __m512i acc = _mm512_setzero_si512();
    for (uint32_t i = 0; i < len; i += 64)
        acc = _mm512_dpbusd_epi32(acc, ones, _mm512_maskz_loadu_epi8(tailMask(len - i), w + i));
    return _mm512_reduce_add_epi32(acc);
}

// 16 accumulators (index 4p + o) -> one vector of their totals in the same order.
__m512i reduce16(const __m512i* a) noexcept {
    __m512i pairs[8], quads[4];
    for (int i = 0; i < 8; ++i)
        pairs[i] = _mm512_add_epi32(_mm512_unpacklo_epi32(a[2 * i], a[2 * i + 1]),
                                    _mm512_unpackhi_epi32(a[2 * i], a[2 * i + 1]));
    for (int i = 0; i < 4; ++i)
        quads[i] = _mm512_add_epi32(_mm512_unpacklo_epi64(pairs[2 * i], pairs[2 * i + 1]),
                                    _mm512_unpackhi_epi64(pairs[2 * i], pairs[2 * i + 1]));
    const __m512i xy = _mm512_add_epi32(_mm512_shuffle_i32x4(quads[0], quads[1], 0x44),
                                        _mm512_shuffle_i32x4(quads[0], quads[1], 0xEE));
    const __m512i zw = _mm512_add_epi32(_mm512_shuffle_i32x4(quads[2], quads[3], 0x44),
                                        _mm512_shuffle_i32x4(quads[2], quads[3], 0xEE));
    return _mm512_add_epi32(_mm512_shuffle_i32x4(xy, zw, 0x88), _mm512_shuffle_i32x4(xy, zw, 0xDD));
}

// Raw sums of (q + 128) * w for 4 patches x 4 weight rows.
__m512i dot4x4(const int8_t* const* patch, const int8_t* const* w, uint32_t len) noexcept {
    __m512i acc[16];
    for (auto& v : acc) v = _mm512_setzero_si512();
    const __m512i bias = _mm512_set1_epi8(static_cast<char>(0x80));
    for (uint32_t i = 0; i < len; i += 64) {
        const __mmask64 m = tailMask(len - i);
        __m512i x[kPixels], b[kChannels];
        for (uint32_t o = 0; o < kChannels; ++o) b[o] = _mm512_maskz_loadu_epi8(m, w[o] + i);
        for (uint32_t p = 0; p < kPixels; ++p)
            x[p] = _mm512_xor_si512(_mm512_maskz_loadu_epi8(m, patch[p] + i), bias);
        for (uint32_t p = 0; p < kPixels; ++p)
            for (uint32_t o = 0; o < kChannels; ++o)
                acc[4 * p + o] = _mm512_dpbusd_epi32(acc[4 * p + o], x[p], b[o]);
    }
    return reduce16(acc);
}

// Per group of 4 channels: bias minus the zero-point correction, and the requantisation
// vectors for 2 pixels x 4 channels (one 256-bit half of the 16 results).
struct QuadQuant {
    __m512i offset;
    avx2::Requant requant;
};

QuadQuant quadQuant(const ConvArgs& a, const uint32_t* oc, uint32_t len) noexcept {
    alignas(16) int32_t off[4], mult[4], shift[4];
    for (uint32_t o = 0; o < kChannels; ++o) {
        const int32_t sw = sumWeights(a.weights + static_cast<size_t>(oc[o]) * len, len);
        off[o] = a.bias[oc[o]] - (128 + a.inZeroPoint) * sw;
        mult[o] = a.multiplier[oc[o]];
        shift[o] = a.shift[oc[o]];
    }
    const __m128i m = _mm_load_si128(reinterpret_cast<const __m128i*>(mult));
    const __m128i s = _mm_load_si128(reinterpret_cast<const __m128i*>(shift));
    return QuadQuant{_mm512_broadcast_i32x4(_mm_load_si128(reinterpret_cast<const __m128i*>(off))),
                     avx2::makeRequant(_mm256_broadcastsi128_si256(m), _mm256_broadcastsi128_si256(s),
                                       a.outZeroPoint, a.actMin, a.actMax)};
}

void channelsOf(uint32_t oc, uint32_t outC, uint32_t* out) noexcept {
    for (uint32_t o = 0; o < kChannels; ++o) out[o] = oc + o < outC ? oc + o : outC - 1;
}

}  // namespace

void convVnni(const ConvArgs& a, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    const uint32_t k = a.kernel, inC = a.inShape.c, outW = a.outShape.w, outC = a.outShape.c;
    const uint32_t len = k * k * inC;
    if (k != 1 && len > kMaxPatch) {
        convReference(a, rowBegin, rowEnd);
        return;
    }
    alignas(64) int8_t scratch[kPixels][kMaxPatch];
    QuadQuant quants[kBlockQuads];
    const uint32_t first = rowBegin * outW, last = rowEnd * outW;
    for (uint32_t block = 0; block < outC; block += kChannels * kBlockQuads) {
        const uint32_t span = kChannels * kBlockQuads;
        const uint32_t blockEnd = block + span < outC ? block + span : outC;
        for (uint32_t oc = block; oc < blockEnd; oc += kChannels) {
            uint32_t chans[kChannels];
            channelsOf(oc, outC, chans);
            quants[(oc - block) / kChannels] = quadQuant(a, chans, len);
        }
        for (uint32_t pix = first; pix < last; pix += kPixels) {
            const uint32_t count = last - pix < kPixels ? last - pix : kPixels;
            const int8_t* patch[kPixels];
            for (uint32_t j = 0; j < kPixels; ++j) {
                const uint32_t q = pix + (j < count ? j : count - 1);
                const uint32_t oy = q / outW, ox = q % outW;
                if (k == 1) {
                    patch[j] = a.input + (size_t{oy} * a.stride * a.inShape.w + size_t{ox} * a.stride) * inC;
                } else {
                    gatherPatch(a, oy, ox, scratch[j]);
                    patch[j] = scratch[j];
                }
            }
            int8_t* out = a.output + static_cast<size_t>(pix) * outC;
            for (uint32_t oc = block; oc < blockEnd; oc += kChannels) {
                uint32_t chans[kChannels];
                channelsOf(oc, outC, chans);
                const int8_t* w[kChannels];
                for (uint32_t o = 0; o < kChannels; ++o) w[o] = a.weights + size_t{chans[o]} * len;
                const QuadQuant& q = quants[(oc - block) / kChannels];
                const __m512i acc = _mm512_add_epi32(dot4x4(patch, w, len), q.offset);
                const __m128i lo = avx2::packToInt8(avx2::requantize(_mm512_castsi512_si256(acc), q.requant));
                const __m128i hi = avx2::packToInt8(avx2::requantize(_mm512_extracti64x4_epi64(acc, 1), q.requant));
                alignas(16) int8_t bytes[16];
                _mm_store_si128(reinterpret_cast<__m128i*>(bytes), _mm_unpacklo_epi64(lo, hi));
                const uint32_t valid = outC - oc < kChannels ? outC - oc : kChannels;
                for (uint32_t j = 0; j < count; ++j) std::memcpy(out + j * outC + oc, bytes + 4 * j, valid);
            }
        }
    }
}

const KernelSet& vnniKernels() noexcept {
    static constexpr KernelSet kSet{"avx512-vnni", convVnni, depthwiseAvx2, addAvx2};
    return kSet;
}

}  // namespace vision::kernels
