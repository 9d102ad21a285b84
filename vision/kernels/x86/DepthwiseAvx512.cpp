// SPDX-License-Identifier: MIT
// AVX-512 3x3 depthwise convolution, 32 channels per step (other kernel sizes, and fewer than
// 32 channels, go to the AVX2 one). Channel tails use masked loads and stores, so every channel count takes this path.
// Taps go in pairs through vpmaddwd (int16 pairs into int32: |q w| <= 2^14, exact); unpack
// works per 128-bit lane, so one accumulator holds channels 0-3, 8-11, 16-19, 24-27 and the
// other 4-7, 12-15, 20-23, 28-31; the bias and requantisation are laid out in that order and
// vpackssdw puts the channels back in order. The input zero point is folded into the bias, and
// a tap outside the input reads a row of zero points, which then adds exactly nothing.
// Built with -mavx512f -mavx512bw.
#if defined(__GNUC__) && !defined(__clang__)  // Clang has no such warning
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC bug 105593, see ConvVnni.cpp
#endif
#include <cstring>

#include "vision/kernels/Taps.hpp"
#include "vision/kernels/x86/RequantAvx512.hpp"
#include "vision/kernels/x86/X86Kernels.hpp"

namespace vision::kernels {
namespace {

constexpr uint32_t kChannels = 32;
constexpr uint32_t kTaps = 9;

// 32 bytes (those in `lanes`; the rest read as 0 and never touched) widened to int16. The
// 512-bit masked load needs only AVX512BW, where the 256-bit one would need AVX512VL too.
__m512i load32x16(const int8_t* p, __mmask32 lanes) noexcept {
    return _mm512_cvtepi8_epi16(_mm512_castsi512_si256(_mm512_maskz_loadu_epi8(__mmask64{lanes}, p)));
}

struct Block {
    __m512i wLo[5], wHi[5];  // tap pairs (0,1) (2,3) (4,5) (6,7) (8,-), interleaved
    __m512i biasLo, biasHi;  // zero point folded in, in accumulator order
    avx512::Requant qLo, qHi;
    __mmask32 lanes;         // the block's channels that exist
};

// Channel of accumulator lane j: lo holds 4-channel groups 0, 2, 4, 6; hi groups 1, 3, 5, 7.
uint32_t laneChannel(uint32_t j, uint32_t half) noexcept { return (j / 4) * 8 + half * 4 + j % 4; }

Block makeBlock(const ConvArgs& a, uint32_t ch) noexcept {
    Block b;
    const uint32_t c = a.inShape.c, count = c - ch < kChannels ? c - ch : kChannels;
    b.lanes = count == kChannels ? ~__mmask32{0} : static_cast<__mmask32>((1u << count) - 1u);
    __m512i w[kTaps + 1];
    for (uint32_t t = 0; t < kTaps; ++t) w[t] = load32x16(a.weights + size_t{t} * c + ch, b.lanes);
    w[kTaps] = _mm512_setzero_si512();
    for (uint32_t p = 0; p < 5; ++p) {
        b.wLo[p] = _mm512_unpacklo_epi16(w[2 * p], w[2 * p + 1]);
        b.wHi[p] = _mm512_unpackhi_epi16(w[2 * p], w[2 * p + 1]);
    }
    int32_t folded[kChannels] = {};
    foldZeroPoint(a, ch, count, folded);
    alignas(64) int32_t bias[2][16], mult[2][16], shift[2][16];
    for (uint32_t half = 0; half < 2; ++half)
        for (uint32_t j = 0; j < 16; ++j) {
            const uint32_t i = laneChannel(j, half);
            const bool real = i < count;  // missing channels: any valid (multiplier, shift)
            bias[half][j] = real ? folded[i] : 0;
            mult[half][j] = real ? a.multiplier[ch + i] : 0;
            shift[half][j] = real ? a.shift[ch + i] : 0;
        }
    const auto v = [](const int32_t* p) { return _mm512_load_si512(p); };
    b.biasLo = v(bias[0]);
    b.biasHi = v(bias[1]);
    b.qLo = avx512::makeRequant(v(mult[0]), v(shift[0]), a.outZeroPoint, a.actMin, a.actMax);
    b.qHi = avx512::makeRequant(v(mult[1]), v(shift[1]), a.outZeroPoint, a.actMin, a.actMax);
    return b;
}

// One output pixel of one block from its nine tap pointers (row-major window).
template <typename Tap>
void windowAt(const Block& b, Tap tap, int8_t* out) noexcept {
    __m512i lo = b.biasLo, hi = b.biasHi;
    for (uint32_t p = 0; p < 4; ++p) {
        const __m512i qa = load32x16(tap(2 * p), b.lanes), qb = load32x16(tap(2 * p + 1), b.lanes);
        lo = _mm512_add_epi32(lo, _mm512_madd_epi16(_mm512_unpacklo_epi16(qa, qb), b.wLo[p]));
        hi = _mm512_add_epi32(hi, _mm512_madd_epi16(_mm512_unpackhi_epi16(qa, qb), b.wHi[p]));
    }
    const __m512i q8 = load32x16(tap(8), b.lanes), zero = _mm512_setzero_si512();
    lo = _mm512_add_epi32(lo, _mm512_madd_epi16(_mm512_unpacklo_epi16(q8, zero), b.wLo[4]));
    hi = _mm512_add_epi32(hi, _mm512_madd_epi16(_mm512_unpackhi_epi16(q8, zero), b.wHi[4]));
    const __m512i words = _mm512_packs_epi32(avx512::requantize(lo, b.qLo), avx512::requantize(hi, b.qHi));
    _mm512_mask_cvtsepi16_storeu_epi8(out, b.lanes, words);
}

// A window with taps anywhere (borders: those outside the input point at zero points).
void window(const Block& b, const int8_t* const* tap, int8_t* out) noexcept {
    windowAt(b, [tap](uint32_t t) { return tap[t]; }, out);
}

// A window wholly inside the input, `in` at its top-left tap: fixed offsets, no checks.
void window(const Block& b, const int8_t* in, size_t rowBytes, size_t c, int8_t* out) noexcept {
    windowAt(b, [in, rowBytes, c](uint32_t t) { return in + (t / 3) * rowBytes + (t % 3) * c; }, out);
}

}  // namespace

void depthwiseAvx512(const ConvArgs& a, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    if (a.kernel != 3 || a.inShape.c < kChannels) {  // fewer channels fill AVX2's 16 lanes better
        depthwiseAvx2(a, rowBegin, rowEnd);
        return;
    }
    alignas(64) int8_t zeroPoints[kChannels];
    std::memset(zeroPoints, a.inZeroPoint, sizeof zeroPoints);
    const uint32_t outW = a.outShape.w, c = a.outShape.c;
    const int32_t inH = a.inShape.h, inW = a.inShape.w;
    const size_t rowBytes = size_t{a.inShape.w} * c;
    for (uint32_t ch = 0; ch < c; ch += kChannels) {
        const Block b = makeBlock(a, ch);
        for (uint32_t oy = rowBegin; oy < rowEnd; ++oy) {
            const int32_t y0 = static_cast<int32_t>(oy) * a.stride - a.padTop;
            const int8_t* rows[3];
            for (int32_t ky = 0; ky < 3; ++ky) {
                const int32_t y = y0 + ky;
                rows[ky] = y >= 0 && y < inH ? a.input + static_cast<size_t>(y) * rowBytes + ch : nullptr;
            }
            const bool rowsInside = rows[0] != nullptr && rows[2] != nullptr;
            for (uint32_t ox = 0; ox < outW; ++ox) {
                const int32_t x0 = static_cast<int32_t>(ox) * a.stride - a.padLeft;
                int8_t* out = a.output + (size_t{oy} * outW + ox) * c + ch;
                if (rowsInside && x0 >= 0 && x0 + 2 < inW) {
                    window(b, rows[0] + static_cast<size_t>(x0) * c, rowBytes, c, out);
                    continue;
                }
                const int8_t* tap[kTaps];
                for (int32_t ky = 0; ky < 3; ++ky)
                    for (int32_t kx = 0; kx < 3; ++kx) {
                        const int32_t x = x0 + kx;
                        tap[ky * 3 + kx] = rows[ky] != nullptr && x >= 0 && x < inW
                                               ? rows[ky] + static_cast<size_t>(x) * c
                                               : zeroPoints;
                    }
                window(b, tap, out);
            }
        }
    }
}

}  // namespace vision::kernels
