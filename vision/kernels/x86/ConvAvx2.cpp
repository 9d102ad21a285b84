// SPDX-License-Identifier: MIT
// AVX2 convolution for long dot products (those ConvLanesAvx2.cpp cannot stage on its stack):
// 4 output pixels x 2 output channels per step, reduced horizontally. Inputs minus their zero point
// and weights are widened to int16 and multiplied pairwise into int32 (vpmaddwd), which is
// exact, so the integer sums equal the reference's whatever the order; requantisation is the
// lane-wise twin of QuantMath.hpp. Built with -mavx2 -mfma; dispatched only on AVX2 CPUs.
#include <cstring>

#include "vision/kernels/Taps.hpp"
#include "vision/QuantMath.hpp"
#include "vision/kernels/Reference.hpp"
#include "vision/kernels/x86/RequantAvx2.hpp"
#include "vision/kernels/x86/X86Kernels.hpp"

namespace vision::kernels {
namespace {

constexpr uint32_t kPixels = 4;
constexpr uint32_t kMaxPatch = 2304;  // 3x3 x 256 channels; longer patches use the reference
constexpr uint32_t kBlockPairs = 32;  // output channels per block / 2

// Where each of the 4 pixels' input patch (dot-product operand) starts; 1x1 convolutions read
// the input in place, larger kernels gather the window into `scratch`, padding = zero point.
struct Patches {
    const int8_t* row[kPixels];
};

// 8 accumulators (pixel p, channel o at index 2p + o) -> one vector [p0o0 p0o1 p1o0 ... p3o1].
__m256i reduce8(const __m256i* acc) noexcept {
    const __m256i h0 = _mm256_hadd_epi32(acc[0], acc[1]);
    const __m256i h1 = _mm256_hadd_epi32(acc[2], acc[3]);
    const __m256i h2 = _mm256_hadd_epi32(acc[4], acc[5]);
    const __m256i h3 = _mm256_hadd_epi32(acc[6], acc[7]);
    const __m256i h4 = _mm256_hadd_epi32(h0, h1);
    const __m256i h5 = _mm256_hadd_epi32(h2, h3);
    return _mm256_add_epi32(_mm256_permute2x128_si256(h4, h5, 0x20),
                            _mm256_permute2x128_si256(h4, h5, 0x31));
}

// Dot products of 4 patches with 2 weight rows, `len` long; returns them as reduce8 orders.
__m256i dot4x2(const Patches& p, const int8_t* w0, const int8_t* w1, uint32_t len,
               int32_t zeroPoint) noexcept {
    __m256i acc[8];
    for (auto& v : acc) v = _mm256_setzero_si256();
    const __m256i zp = _mm256_set1_epi16(static_cast<int16_t>(zeroPoint));
    uint32_t i = 0;
    for (; i + 16 <= len; i += 16) {
        const __m256i b0 = _mm256_cvtepi8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(w0 + i)));
        const __m256i b1 = _mm256_cvtepi8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(w1 + i)));
        for (uint32_t k = 0; k < kPixels; ++k) {
            const __m256i x = _mm256_sub_epi16(
                _mm256_cvtepi8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p.row[k] + i))), zp);
            acc[2 * k] = _mm256_add_epi32(acc[2 * k], _mm256_madd_epi16(x, b0));
            acc[2 * k + 1] = _mm256_add_epi32(acc[2 * k + 1], _mm256_madd_epi16(x, b1));
        }
    }
    __m256i sums = reduce8(acc);
    if (i < len) {
        alignas(32) int32_t tail[8] = {};
        for (uint32_t k = 0; k < kPixels; ++k) {
            for (uint32_t j = i; j < len; ++j) {
                const int32_t x = p.row[k][j] - zeroPoint;
                tail[2 * k] += x * w0[j];
                tail[2 * k + 1] += x * w1[j];
            }
        }
        sums = _mm256_add_epi32(sums, _mm256_load_si256(reinterpret_cast<const __m256i*>(tail)));
    }
    return sums;
}

// Per-lane bias and requantisation for the channel pair (oc, oc1), repeated for 4 pixels.
struct PairQuant {
    __m256i bias;
    avx2::Requant requant;
};

PairQuant pairQuant(const ConvArgs& a, uint32_t oc, uint32_t oc1) noexcept {
    const __m256i bias = _mm256_setr_epi32(a.bias[oc], a.bias[oc1], a.bias[oc], a.bias[oc1],
                                           a.bias[oc], a.bias[oc1], a.bias[oc], a.bias[oc1]);
    const __m256i mult = _mm256_setr_epi32(a.multiplier[oc], a.multiplier[oc1], a.multiplier[oc],
                                           a.multiplier[oc1], a.multiplier[oc], a.multiplier[oc1],
                                           a.multiplier[oc], a.multiplier[oc1]);
    const __m256i shift = _mm256_setr_epi32(a.shift[oc], a.shift[oc1], a.shift[oc], a.shift[oc1],
                                            a.shift[oc], a.shift[oc1], a.shift[oc], a.shift[oc1]);
    return PairQuant{bias, avx2::makeRequant(mult, shift, a.outZeroPoint, a.actMin, a.actMax)};
}

}  // namespace

void convAvx2Long(const ConvArgs& a, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    const uint32_t k = a.kernel, inC = a.inShape.c, outW = a.outShape.w, outC = a.outShape.c;
    const uint32_t len = k * k * inC;
    const bool inPlace = k == 1;
    if (!inPlace && len > kMaxPatch) {
        convReference(a, rowBegin, rowEnd);
        return;
    }
    alignas(32) int8_t scratch[kPixels][kMaxPatch];
    PairQuant quants[kBlockPairs];
    const uint32_t first = rowBegin * outW, last = rowEnd * outW;
    // Channel blocks outermost so each block's requantisation vectors are built once.
    for (uint32_t block = 0; block < outC; block += 2 * kBlockPairs) {
        const uint32_t blockEnd = block + 2 * kBlockPairs < outC ? block + 2 * kBlockPairs : outC;
        for (uint32_t oc = block; oc < blockEnd; oc += 2)
            quants[(oc - block) / 2] = pairQuant(a, oc, oc + 1 < outC ? oc + 1 : oc);
        for (uint32_t pix = first; pix < last; pix += kPixels) {
            const uint32_t count = last - pix < kPixels ? last - pix : kPixels;
            Patches p;
            for (uint32_t j = 0; j < kPixels; ++j) {
                const uint32_t q = pix + (j < count ? j : count - 1);  // repeat the last pixel
                const uint32_t oy = q / outW, ox = q % outW;
                if (inPlace) {
                    const size_t y = size_t{oy} * a.stride, x = size_t{ox} * a.stride;
                    p.row[j] = a.input + (y * a.inShape.w + x) * inC;
                } else {
                    gatherPatch(a, oy, ox, scratch[j]);
                    p.row[j] = scratch[j];
                }
            }
            int8_t* out = a.output + static_cast<size_t>(pix) * outC;
            for (uint32_t oc = block; oc < blockEnd; oc += 2) {
                const uint32_t oc1 = oc + 1 < outC ? oc + 1 : oc;
                const PairQuant& q = quants[(oc - block) / 2];
                const __m256i acc = _mm256_add_epi32(
                    dot4x2(p, a.weights + static_cast<size_t>(oc) * len,
                           a.weights + static_cast<size_t>(oc1) * len, len, a.inZeroPoint),
                    q.bias);
                alignas(16) int8_t bytes[16];
                _mm_store_si128(reinterpret_cast<__m128i*>(bytes),
                                avx2::packToInt8(avx2::requantize(acc, q.requant)));
                for (uint32_t j = 0; j < count; ++j) {
                    out[j * outC + oc] = bytes[2 * j];
                    if (oc1 != oc) out[j * outC + oc1] = bytes[2 * j + 1];
                }
            }
        }
    }
}

}  // namespace vision::kernels
