// SPDX-License-Identifier: MIT
// AVX2 depthwise convolution (16 channels per step, int16 products are exact: |q - zp| <= 255,
// |w| <= 128) and add (8 elements per step), with the lane-wise requantisation of
// RequantAvx2.hpp; channel and element tails fall back to the scalar formulas.
#include "vision/kernels/Taps.hpp"
#include "vision/QuantMath.hpp"
#include "vision/kernels/Reference.hpp"
#include "vision/kernels/x86/RequantAvx2.hpp"
#include "vision/kernels/x86/X86Kernels.hpp"

namespace vision::kernels {
namespace {

__m256i load16x16(const int8_t* p) noexcept {
    return _mm256_cvtepi8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}
__m256i load8x32(const int8_t* p) noexcept {
    return _mm256_cvtepi8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(p)));
}
__m256i load32(const int32_t* p) noexcept {
    return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
}

// One output pixel, channels [ch, ch + 16).
void depthwise16(const ConvArgs& a, int32_t y0, int32_t x0, uint32_t ch, int8_t* out) noexcept {
    const int32_t k = a.kernel, c = a.inShape.c;
    const __m256i zp = _mm256_set1_epi16(static_cast<int16_t>(a.inZeroPoint));
    __m256i lo = load32(a.bias + ch), hi = load32(a.bias + ch + 8);
    for (int32_t ky = 0; ky < k; ++ky) {
        const int32_t y = y0 + ky;
        if (y < 0 || y >= a.inShape.h) continue;
        for (int32_t kx = 0; kx < k; ++kx) {
            const int32_t x = x0 + kx;
            if (x < 0 || x >= a.inShape.w) continue;
            const __m256i q = _mm256_sub_epi16(
                load16x16(a.input + static_cast<size_t>((y * a.inShape.w + x) * c) + ch), zp);
            const __m256i w = load16x16(a.weights + static_cast<size_t>((ky * k + kx) * c) + ch);
            const __m256i prod = _mm256_mullo_epi16(q, w);
            lo = _mm256_add_epi32(lo, _mm256_cvtepi16_epi32(_mm256_castsi256_si128(prod)));
            hi = _mm256_add_epi32(hi, _mm256_cvtepi16_epi32(_mm256_extracti128_si256(prod, 1)));
        }
    }
    const avx2::Requant q0 = avx2::makeRequant(load32(a.multiplier + ch), load32(a.shift + ch),
                                               a.outZeroPoint, a.actMin, a.actMax);
    const avx2::Requant q1 = avx2::makeRequant(load32(a.multiplier + ch + 8),
                                               load32(a.shift + ch + 8), a.outZeroPoint, a.actMin,
                                               a.actMax);
    const __m256i r0 = avx2::requantize(lo, q0), r1 = avx2::requantize(hi, q1);
    const __m256i words = _mm256_permute4x64_epi64(_mm256_packs_epi32(r0, r1), 0xD8);
    const __m128i bytes = _mm_packs_epi16(_mm256_castsi256_si128(words),
                                          _mm256_extracti128_si256(words, 1));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out), bytes);
}

// 3x3 fast path state for one block of 16 channels. Inside the input every tap is present, so
// the zero point folds into the bias (foldZeroPoint) and the pixel loop multiplies raw inputs. Taps go in pairs through vpmaddwd (int16 pairs into int32: |q w| <= 2^14, exact),
// interleaved with unpack, which keeps channels 0-3 and 8-11 in one accumulator and 4-7 and
// 12-15 in the other; the bias and the requantisation are loaded in that order, and the final
// packs put the channels back in order.
struct Block3x3 {
    __m256i wLo[5], wHi[5];  // tap pairs (0,1) (2,3) (4,5) (6,7) (8,-), interleaved
    __m256i biasLo, biasHi;  // zero point folded in; channels 0-3|8-11 and 4-7|12-15
    avx2::Requant q0, q1;
};

// Lanes ch+[0,4) | ch+[8,12) (offset 0) or ch+[4,8) | ch+[12,16) (offset 4).
__m256i loadSplit(const int32_t* p, uint32_t offset) noexcept {
    return _mm256_setr_m128i(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p + offset)),
                             _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 8 + offset)));
}

Block3x3 block3x3(const ConvArgs& a, uint32_t ch) noexcept {
    Block3x3 b;
    const uint32_t c = a.inShape.c;
    __m256i w[10];
    for (uint32_t t = 0; t < 9; ++t) w[t] = load16x16(a.weights + size_t{t} * c + ch);
    w[9] = _mm256_setzero_si256();
    for (uint32_t p = 0; p < 5; ++p) {
        b.wLo[p] = _mm256_unpacklo_epi16(w[2 * p], w[2 * p + 1]);
        b.wHi[p] = _mm256_unpackhi_epi16(w[2 * p], w[2 * p + 1]);
    }
    int32_t folded[16];
    foldZeroPoint(a, ch, 16, folded);
    b.biasLo = loadSplit(folded, 0);
    b.biasHi = loadSplit(folded, 4);
    b.q0 = avx2::makeRequant(loadSplit(a.multiplier + ch, 0), loadSplit(a.shift + ch, 0), a.outZeroPoint,
                             a.actMin, a.actMax);
    b.q1 = avx2::makeRequant(loadSplit(a.multiplier + ch, 4), loadSplit(a.shift + ch, 4), a.outZeroPoint,
                             a.actMin, a.actMax);
    return b;
}

void store16(const Block3x3& b, __m256i lo, __m256i hi, int8_t* out) noexcept {
    // packs works per 128-bit lane: [0-3, 4-7 | 8-11, 12-15], the channels in order.
    const __m256i words = _mm256_packs_epi32(avx2::requantize(lo, b.q0), avx2::requantize(hi, b.q1));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out),
                     _mm_packs_epi16(_mm256_castsi256_si128(words), _mm256_extracti128_si256(words, 1)));
}

// A pixel whose 3x3 window lies inside the input: no bounds checks. `in` points at the
// window's top-left pixel, channel ch.
void interior3x3(const Block3x3& b, const int8_t* in, size_t rowBytes, size_t c, int8_t* out) noexcept {
    __m256i lo = b.biasLo, hi = b.biasHi;
    const size_t off[9] = {0, c, 2 * c, rowBytes, rowBytes + c, rowBytes + 2 * c, 2 * rowBytes, 2 * rowBytes + c,
                           2 * rowBytes + 2 * c};
    for (uint32_t p = 0; p < 4; ++p) {
        const __m256i qa = load16x16(in + off[2 * p]), qb = load16x16(in + off[2 * p + 1]);
        lo = _mm256_add_epi32(lo, _mm256_madd_epi16(_mm256_unpacklo_epi16(qa, qb), b.wLo[p]));
        hi = _mm256_add_epi32(hi, _mm256_madd_epi16(_mm256_unpackhi_epi16(qa, qb), b.wHi[p]));
    }
    const __m256i q8 = load16x16(in + off[8]), zero = _mm256_setzero_si256();
    lo = _mm256_add_epi32(lo, _mm256_madd_epi16(_mm256_unpacklo_epi16(q8, zero), b.wLo[4]));
    hi = _mm256_add_epi32(hi, _mm256_madd_epi16(_mm256_unpackhi_epi16(q8, zero), b.wHi[4]));
    store16(b, lo, hi, out);
}

// 3x3 depthwise, channel blocks outermost; border pixels take the checked path.
void depthwise3x3(const ConvArgs& a, uint32_t rowBegin, uint32_t rowEnd, uint32_t blocks) noexcept {
    const uint32_t outW = a.outShape.w, c = a.outShape.c;
    const int32_t inH = a.inShape.h, inW = a.inShape.w;
    const size_t rowBytes = size_t{a.inShape.w} * c;
    for (uint32_t blk = 0; blk < blocks; ++blk) {
        const uint32_t ch = blk * 16;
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
                    depthwise16(a, y0, x0, ch, out);
            }
        }
    }
}

}  // namespace

void depthwiseAvx2(const ConvArgs& a, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    if (a.kernel == 3 && a.outShape.c >= 16) {
        const uint32_t blocks = a.outShape.c / 16u;
        depthwise3x3(a, rowBegin, rowEnd, blocks);
        if (blocks * 16u == a.outShape.c) return;
        // The remaining channels (< 16) take the general loop below, channels from 16 * blocks.
        const uint32_t outW = a.outShape.w, c = a.outShape.c;
        for (uint32_t oy = rowBegin; oy < rowEnd; ++oy)
            for (uint32_t ox = 0; ox < outW; ++ox) {
                const int32_t y0 = static_cast<int32_t>(oy) * a.stride - a.padTop;
                const int32_t x0 = static_cast<int32_t>(ox) * a.stride - a.padLeft;
                int8_t* out = a.output + (static_cast<size_t>(oy) * outW + ox) * c;
                for (uint32_t ch = blocks * 16u; ch < c; ++ch)
                    out[ch] = requantize(scalarDepthwise(a, y0, x0, ch), a.multiplier[ch],
                                         a.shift[ch], a.outZeroPoint, a.actMin, a.actMax);
            }
        return;
    }
    const uint32_t outW = a.outShape.w, c = a.outShape.c;
    for (uint32_t oy = rowBegin; oy < rowEnd; ++oy) {
        for (uint32_t ox = 0; ox < outW; ++ox) {
            const int32_t y0 = static_cast<int32_t>(oy) * a.stride - a.padTop;
            const int32_t x0 = static_cast<int32_t>(ox) * a.stride - a.padLeft;
            int8_t* out = a.output + (static_cast<size_t>(oy) * outW + ox) * c;
            uint32_t ch = 0;
            for (; ch + 16 <= c; ch += 16) depthwise16(a, y0, x0, ch, out + ch);
            for (; ch < c; ++ch)
                out[ch] = requantize(scalarDepthwise(a, y0, x0, ch), a.multiplier[ch], a.shift[ch],
                                     a.outZeroPoint, a.actMin, a.actMax);
        }
    }
}

void addAvx2(const AddArgs& a, size_t begin, size_t end) noexcept {
    const __m256i zp1 = _mm256_set1_epi32(a.input1ZeroPoint);
    const __m256i zp2 = _mm256_set1_epi32(a.input2ZeroPoint);
    const __m128i left = _mm_cvtsi32_si128(a.leftShift);
    const avx2::Requant q1 = avx2::makeRequant(_mm256_set1_epi32(a.multiplier1),
                                               _mm256_set1_epi32(a.shift1), 0, INT32_MIN, INT32_MAX);
    const avx2::Requant q2 = avx2::makeRequant(_mm256_set1_epi32(a.multiplier2),
                                               _mm256_set1_epi32(a.shift2), 0, INT32_MIN, INT32_MAX);
    const avx2::Requant qo = avx2::makeRequant(_mm256_set1_epi32(a.outMultiplier),
                                               _mm256_set1_epi32(a.outShift), a.outZeroPoint,
                                               a.actMin, a.actMax);
    size_t i = begin;
    for (; i + 8 <= end; i += 8) {
        const __m256i v1 = _mm256_sll_epi32(_mm256_sub_epi32(load8x32(a.input1 + i), zp1), left);
        const __m256i v2 = _mm256_sll_epi32(_mm256_sub_epi32(load8x32(a.input2 + i), zp2), left);
        const __m256i sum = _mm256_add_epi32(avx2::requantize(v1, q1), avx2::requantize(v2, q2));
        _mm_storel_epi64(reinterpret_cast<__m128i*>(a.output + i),
                         avx2::packToInt8(avx2::requantize(sum, qo)));
    }
    if (i < end) addReference(a, i, end);
}

const KernelSet& avx2Kernels() noexcept {
    static constexpr KernelSet kSet{"avx2", convAvx2, depthwiseAvx2, addAvx2, convPackedBytesAvx2,
                                    convPackAvx2};
    return kSet;
}

}  // namespace vision::kernels
