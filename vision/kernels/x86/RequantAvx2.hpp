// SPDX-License-Identifier: MIT
#pragma once
// Include only from files built with -mavx2: the lane-by-lane twin of QuantMath.hpp.
#include <immintrin.h>

#include <cstdint>

namespace vision::kernels::avx2 {

// Per-lane requantisation parameters, split once from the (multiplier, shift) pairs; what
// depends on the shift alone (the rounding mask, the odd lanes' multiplier) is worked out here
// so the per-pixel sequence is short, and the left shift is skipped when no lane has one.
struct Requant {
    __m256i multiplier;
    __m256i multiplierOdd;  // the odd lanes' multiplier, in the low dword of each 64-bit lane
    __m256i leftShift;
    __m256i rightShift;
    __m256i remainderMask;  // 2^rightShift - 1
    __m256i halfMask;       // remainderMask / 2: the rounding threshold for x >= 0
    __m256i zeroPoint;
    __m256i actMin;
    __m256i actMax;
    bool anyLeftShift;
};

inline Requant makeRequant(__m256i multiplier, __m256i shift, int32_t zeroPoint, int32_t actMin,
                           int32_t actMax) noexcept {
    const __m256i zero = _mm256_setzero_si256(), one = _mm256_set1_epi32(1);
    const __m256i left = _mm256_max_epi32(shift, zero);
    const __m256i right = _mm256_max_epi32(_mm256_sub_epi32(zero, shift), zero);
    const __m256i mask = _mm256_sub_epi32(_mm256_sllv_epi32(one, right), one);
    return Requant{multiplier, _mm256_srli_epi64(multiplier, 32), left, right, mask,
                   _mm256_srli_epi32(mask, 1), _mm256_set1_epi32(zeroPoint), _mm256_set1_epi32(actMin),
                   _mm256_set1_epi32(actMax), _mm256_testz_si256(left, left) == 0};
}

// x * 2^left, saturated, left in [0, 30] per lane.
inline __m256i saturatingLeftShift(__m256i x, __m256i left) noexcept {
    const __m256i shifted = _mm256_sllv_epi32(x, left);
    const __m256i overflow = _mm256_xor_si256(
        _mm256_cmpeq_epi32(_mm256_srav_epi32(shifted, left), x), _mm256_set1_epi32(-1));
    const __m256i saturated =
        _mm256_xor_si256(_mm256_set1_epi32(INT32_MAX), _mm256_srai_epi32(x, 31));
    return _mm256_blendv_epi8(shifted, saturated, overflow);
}

// saturatingRoundingDoublingHighMul per lane, for multipliers >= 0 (the loader guarantees it,
// so the one overflowing case INT32_MIN * INT32_MIN cannot occur). gemmlowp's rounding equals
// floor((a*b + 2^30) / 2^31); the low 32 bits of a logical 64-bit shift by 31 are those of the
// arithmetic one, which AVX2 lacks.
inline __m256i doublingHighMul(__m256i a, const Requant& q) noexcept {
    const __m256i nudge = _mm256_set1_epi64x(int64_t{1} << 30);
    __m256i even = _mm256_add_epi64(_mm256_mul_epi32(a, q.multiplier), nudge);
    __m256i odd = _mm256_add_epi64(_mm256_mul_epi32(_mm256_srli_epi64(a, 32), q.multiplierOdd), nudge);
    even = _mm256_srli_epi64(even, 31);  // result in the low dword
    odd = _mm256_slli_epi64(odd, 1);     // result (bits 31..62) moved into the high dword
    return _mm256_blend_epi32(even, odd, 0xAA);
}

// roundingDivideByPot per lane: round half away from zero, as gemmlowp.
inline __m256i roundingDivideByPot(__m256i x, const Requant& q) noexcept {
    const __m256i remainder = _mm256_and_si256(x, q.remainderMask);
    const __m256i threshold = _mm256_sub_epi32(q.halfMask, _mm256_srai_epi32(x, 31));  // +1 where x < 0
    const __m256i roundUp = _mm256_cmpgt_epi32(remainder, threshold);                  // -1 where rounding
    return _mm256_sub_epi32(_mm256_srav_epi32(x, q.rightShift), roundUp);
}

// requantize() of QuantMath.hpp for 8 lanes; the result stays in int32 lanes.
inline __m256i requantize(__m256i acc, const Requant& q) noexcept {
    const __m256i v = q.anyLeftShift ? saturatingLeftShift(acc, q.leftShift) : acc;
    const __m256i r = _mm256_add_epi32(roundingDivideByPot(doublingHighMul(v, q), q), q.zeroPoint);
    return _mm256_min_epi32(_mm256_max_epi32(r, q.actMin), q.actMax);
}

// Eight int32 lanes (already clamped to int8) to eight bytes in the low 64 bits.
inline __m128i packToInt8(__m256i v) noexcept {
    const __m128i w = _mm_packs_epi32(_mm256_castsi256_si128(v), _mm256_extracti128_si256(v, 1));
    return _mm_packs_epi16(w, w);
}

}  // namespace vision::kernels::avx2
