// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace vision {

// The gemmlowp / TFLite fixed-point arithmetic that every int8 kernel shares. Kernels, scalar or
// SIMD, must give exactly these bits; the SIMD files reproduce these formulas lane by lane.

constexpr int32_t kInt32Min = INT32_MIN;
constexpr int32_t kInt32Max = INT32_MAX;

// round(a * b / 2^31) with ties away from zero, saturating the one overflowing case.
constexpr int32_t saturatingRoundingDoublingHighMul(int32_t a, int32_t b) noexcept {
    if (a == kInt32Min && b == kInt32Min) return kInt32Max;
    const int64_t ab = static_cast<int64_t>(a) * static_cast<int64_t>(b);
    const int64_t nudge = ab >= 0 ? (int64_t{1} << 30) : (1 - (int64_t{1} << 30));
    return static_cast<int32_t>((ab + nudge) / (int64_t{1} << 31));
}

// x / 2^exponent rounded to nearest, ties away from zero; exponent in [0, 31].
constexpr int32_t roundingDivideByPot(int32_t x, int32_t exponent) noexcept {
    const int32_t mask = static_cast<int32_t>((int64_t{1} << exponent) - 1);
    const int32_t remainder = x & mask;
    const int32_t threshold = (mask >> 1) + (x < 0 ? 1 : 0);
    return (x >> exponent) + (remainder > threshold ? 1 : 0);
}

// x * 2^leftShift saturated to int32. TFLite leaves the overflow undefined; we saturate so the
// result is defined and identical on every target (a deliberate, documented deviation).
constexpr int32_t saturatingLeftShift(int32_t x, int32_t leftShift) noexcept {
    const int64_t v = static_cast<int64_t>(x) * (int64_t{1} << leftShift);
    if (v > kInt32Max) return kInt32Max;
    if (v < kInt32Min) return kInt32Min;
    return static_cast<int32_t>(v);
}

// TFLite MultiplyByQuantizedMultiplier: x * multiplier * 2^shift / 2^31, shift in [-31, 30].
constexpr int32_t multiplyByQuantizedMultiplier(int32_t x, int32_t multiplier,
                                                int32_t shift) noexcept {
    const int32_t leftShift = shift > 0 ? shift : 0;
    const int32_t rightShift = shift > 0 ? 0 : -shift;
    return roundingDivideByPot(
        saturatingRoundingDoublingHighMul(saturatingLeftShift(x, leftShift), multiplier),
        rightShift);
}

// Accumulator -> int8 output: requantise, add the output zero point, clamp to the activation
// range (ReLU6 and the int8 limits are both folded into [actMin, actMax]).
constexpr int8_t requantize(int32_t acc, int32_t multiplier, int32_t shift, int32_t outZeroPoint,
                            int32_t actMin, int32_t actMax) noexcept {
    int32_t v = multiplyByQuantizedMultiplier(acc, multiplier, shift) + outZeroPoint;
    if (v < actMin) v = actMin;
    if (v > actMax) v = actMax;
    return static_cast<int8_t>(v);
}

// Limits the loader enforces so no accumulator can overflow int32 in any kernel:
// |(q - zp) * w| <= 255 * 128, times kMaxDotLength, plus |bias| <= kMaxAbsBias, stays < 2^31.
constexpr uint32_t kMaxDotLength = 16384;
constexpr int32_t kMaxAbsBias = 1 << 30;
constexpr int32_t kMinShift = -31;
constexpr int32_t kMaxShift = 30;
constexpr int32_t kMaxAddLeftShift = 22;

}  // namespace vision
