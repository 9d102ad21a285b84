// SPDX-License-Identifier: MIT
#pragma once
// The lane-wise twin of QuantMath.hpp for NEON (armhf with -mfpu=neon-fp-armv8, and aarch64).
#include <arm_neon.h>

#include <cstdint>

namespace vision::kernels::neon {

// Per-lane requantisation parameters, split once from the (multiplier, shift) pairs.
struct Requant {
    int32x4_t multiplier;
    int32x4_t leftShift;
    int32x4_t rightShift;  // as a non-negative exponent
    int32x4_t zeroPoint;
    int32x4_t actMin;
    int32x4_t actMax;
};

inline Requant makeRequant(int32x4_t multiplier, int32x4_t shift, int32_t zeroPoint,
                           int32_t actMin, int32_t actMax) noexcept {
    const int32x4_t zero = vdupq_n_s32(0);
    return Requant{multiplier, vmaxq_s32(shift, zero), vmaxq_s32(vnegq_s32(shift), zero),
                   vdupq_n_s32(zeroPoint), vdupq_n_s32(actMin), vdupq_n_s32(actMax)};
}

// roundingDivideByPot per lane with the scalar formula (exponent in [0, 31]).
inline int32x4_t roundingDivideByPot(int32x4_t x, int32x4_t exponent) noexcept {
    const int32x4_t one = vdupq_n_s32(1);
    const int32x4_t mask = vsubq_s32(vshlq_s32(one, exponent), one);
    const int32x4_t remainder = vandq_s32(x, mask);
    const int32x4_t negative = vreinterpretq_s32_u32(vcltq_s32(x, vdupq_n_s32(0)));  // -1 if x<0
    const int32x4_t threshold = vsubq_s32(vshrq_n_s32(mask, 1), negative);
    const int32x4_t roundUp = vreinterpretq_s32_u32(vcgtq_s32(remainder, threshold));
    return vsubq_s32(vshlq_s32(x, vnegq_s32(exponent)), roundUp);
}

// requantize() per lane: vqshlq saturates the left shift exactly like saturatingLeftShift, and
// vqrdmulhq is gemmlowp's saturating rounding doubling high multiply bit for bit.
inline int32x4_t requantize(int32x4_t acc, const Requant& q) noexcept {
    int32x4_t v = vqshlq_s32(acc, q.leftShift);
    v = vqrdmulhq_s32(v, q.multiplier);
    v = roundingDivideByPot(v, q.rightShift);
    v = vaddq_s32(v, q.zeroPoint);
    return vminq_s32(vmaxq_s32(v, q.actMin), q.actMax);
}

// Two vectors of clamped int32 to eight int8 lanes.
inline int8x8_t packToInt8(int32x4_t a, int32x4_t b) noexcept {
    return vqmovn_s16(vcombine_s16(vqmovn_s32(a), vqmovn_s32(b)));
}

}  // namespace vision::kernels::neon
