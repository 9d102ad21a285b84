// SPDX-License-Identifier: MIT
#pragma once
// Include only from files built with -mavx512f -mavx512bw: the 16-lane twin of QuantMath.hpp's
// requantize(), lane for lane the arithmetic of RequantAvx2.hpp, with mask registers where
// AVX2 needs compare-and-blend.
#include <immintrin.h>

#include <cstdint>

namespace vision::kernels::avx512 {

// Per-lane parameters, split once from (multiplier, shift): what depends on the shift alone is
// worked out here, and the left shift is skipped when no lane has one.
struct Requant {
    __m512i multiplier;
    __m512i multiplierOdd;  // the odd lanes' multiplier, in the low dword of each 64-bit lane
    __m512i leftShift;
    __m512i rightShift;
    __m512i remainderMask;  // 2^rightShift - 1
    __m512i halfMask;       // remainderMask / 2: the rounding threshold for x >= 0
    __m512i zeroPoint;
    __m512i actMin;
    __m512i actMax;
    bool anyLeftShift;
};

inline Requant makeRequant(__m512i multiplier, __m512i shift, int32_t zeroPoint, int32_t actMin,
                           int32_t actMax) noexcept {
    const __m512i zero = _mm512_setzero_si512(), one = _mm512_set1_epi32(1);
    const __m512i left = _mm512_max_epi32(shift, zero);
    const __m512i right = _mm512_max_epi32(_mm512_sub_epi32(zero, shift), zero);
    const __m512i mask = _mm512_sub_epi32(_mm512_sllv_epi32(one, right), one);
    return Requant{multiplier, _mm512_srli_epi64(multiplier, 32), left, right, mask,
                   _mm512_srli_epi32(mask, 1), _mm512_set1_epi32(zeroPoint), _mm512_set1_epi32(actMin),
                   _mm512_set1_epi32(actMax), _mm512_test_epi32_mask(left, left) != 0};
}

// requantize() of QuantMath.hpp for 16 lanes: saturating left shift, rounding doubling high
// multiply (multipliers >= 0, as the loader guarantees), rounding right shift, zero point,
// clamp. The result stays in int32 lanes, already inside [actMin, actMax].
inline __m512i requantize(__m512i x, const Requant& q) noexcept {
    if (q.anyLeftShift) {
        const __m512i shifted = _mm512_sllv_epi32(x, q.leftShift);
        const __mmask16 overflow = _mm512_cmpneq_epi32_mask(_mm512_srav_epi32(shifted, q.leftShift), x);
        const __m512i saturated = _mm512_xor_si512(_mm512_set1_epi32(INT32_MAX), _mm512_srai_epi32(x, 31));
        x = _mm512_mask_mov_epi32(shifted, overflow, saturated);
    }
    // floor((x * m + 2^30) / 2^31) per lane; the low dword of the logical 64-bit shift is the
    // arithmetic one's, and the odd lanes' result is moved up into the high dword.
    const __m512i nudge = _mm512_set1_epi64(int64_t{1} << 30);
    const __m512i even = _mm512_srli_epi64(_mm512_add_epi64(_mm512_mul_epi32(x, q.multiplier), nudge), 31);
    const __m512i odd = _mm512_slli_epi64(
        _mm512_add_epi64(_mm512_mul_epi32(_mm512_srli_epi64(x, 32), q.multiplierOdd), nudge), 1);
    const __m512i high = _mm512_mask_blend_epi32(0xAAAA, even, odd);
    // Round half away from zero: up where the remainder passes half (half + 1 below zero).
    const __m512i remainder = _mm512_and_si512(high, q.remainderMask);
    const __m512i threshold = _mm512_sub_epi32(q.halfMask, _mm512_srai_epi32(high, 31));
    const __mmask16 roundUp = _mm512_cmpgt_epi32_mask(remainder, threshold);
    __m512i r = _mm512_srav_epi32(high, q.rightShift);
    r = _mm512_mask_add_epi32(r, roundUp, r, _mm512_set1_epi32(1));
    r = _mm512_add_epi32(r, q.zeroPoint);
    return _mm512_min_epi32(_mm512_max_epi32(r, q.actMin), q.actMax);
}

}  // namespace vision::kernels::avx512
