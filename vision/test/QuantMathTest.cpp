// SPDX-License-Identifier: MIT
// The fixed-point primitives against hand-computed gemmlowp/TFLite values.
#include "vision/QuantMath.hpp"

#include "CppUTest/TestHarness.h"

using namespace vision;

TEST_GROUP(QuantMath){};

TEST(QuantMath, DoublingHighMulRoundsHalfUpward) {
    // GIVEN b = 2^30 (0.5 in Q31) THEN a * b / 2^31 = a / 2 rounded to nearest with ties toward
    // +infinity: gemmlowp's nudge of 1 - 2^30 with truncating division equals ARM's vqrdmulh
    LONGS_EQUAL(2, saturatingRoundingDoublingHighMul(3, 1 << 30));    // 1.5 -> 2
    LONGS_EQUAL(-1, saturatingRoundingDoublingHighMul(-3, 1 << 30));  // -1.5 -> -1
    LONGS_EQUAL(3, saturatingRoundingDoublingHighMul(5, 1 << 30));    // 2.5 -> 3
    LONGS_EQUAL(-2, saturatingRoundingDoublingHighMul(-5, 1 << 30));  // -2.5 -> -2
    LONGS_EQUAL(-2, saturatingRoundingDoublingHighMul(-7, 1 << 29));  // -1.75 -> -2
    LONGS_EQUAL(1 << 29, saturatingRoundingDoublingHighMul(1 << 30, 1 << 30));
    LONGS_EQUAL(0, saturatingRoundingDoublingHighMul(0, kInt32Max));
    // (2^31 - 1)^2 / 2^31 = 2^31 - 2 + 1/2^31 -> 2147483646
    LONGS_EQUAL(2147483646, saturatingRoundingDoublingHighMul(kInt32Max, kInt32Max));
}

TEST(QuantMath, DoublingHighMulSaturatesTheOneOverflow) {
    // GIVEN INT32_MIN * INT32_MIN (= +1.0 in Q31, not representable) THEN INT32_MAX
    LONGS_EQUAL(kInt32Max, saturatingRoundingDoublingHighMul(kInt32Min, kInt32Min));
    // and INT32_MIN * INT32_MAX is representable: -(2^31 - 1)
    LONGS_EQUAL(-2147483647, saturatingRoundingDoublingHighMul(kInt32Min, kInt32Max));
}

TEST(QuantMath, RoundingDivideByPotTiesAwayFromZero) {
    LONGS_EQUAL(3, roundingDivideByPot(5, 1));    // 2.5
    LONGS_EQUAL(-3, roundingDivideByPot(-5, 1));  // -2.5
    LONGS_EQUAL(2, roundingDivideByPot(4, 1));
    LONGS_EQUAL(2, roundingDivideByPot(7, 2));    // 1.75
    LONGS_EQUAL(-2, roundingDivideByPot(-6, 2));  // -1.5
    LONGS_EQUAL(-1, roundingDivideByPot(-5, 2));  // -1.25
    LONGS_EQUAL(2, roundingDivideByPot(6, 2));    // 1.5 -> 2
}

TEST(QuantMath, RoundingDivideByPotEdges) {
    LONGS_EQUAL(12345, roundingDivideByPot(12345, 0));
    LONGS_EQUAL(-1, roundingDivideByPot(kInt32Min, 31));  // -1.0 exactly
    LONGS_EQUAL(1, roundingDivideByPot(kInt32Max, 31));   // 0.99999... -> 1
    LONGS_EQUAL(0, roundingDivideByPot(1 << 29, 31));     // 0.25 -> 0
    LONGS_EQUAL(-65536, roundingDivideByPot(kInt32Min, 15));
}

TEST(QuantMath, MultiplyByQuantizedMultiplier) {
    // 0.75 = 1610612736 / 2^31 * 2^0 (TFLite QuantizeMultiplier(0.75))
    LONGS_EQUAL(750, multiplyByQuantizedMultiplier(1000, 1610612736, 0));
    LONGS_EQUAL(375, multiplyByQuantizedMultiplier(1000, 1610612736, -1));   // 0.375
    LONGS_EQUAL(1500, multiplyByQuantizedMultiplier(1000, 1610612736, 1));   // 1.5
    LONGS_EQUAL(13, multiplyByQuantizedMultiplier(102, 1 << 30, -2));        // 12.75
    LONGS_EQUAL(-13, multiplyByQuantizedMultiplier(-102, 1 << 30, -2));
    // 101 * 0.25 = 25.25, but the two roundings (50.5 -> 51, 25.5 -> 26) give 26, as in TFLite
    LONGS_EQUAL(26, multiplyByQuantizedMultiplier(101, 1 << 30, -1));
}

TEST(QuantMath, LeftShiftSaturatesInsteadOfOverflowing) {
    // GIVEN x * 2^2 beyond int32 THEN it saturates, then halves: (2^31 - 1) / 2 -> 2^30
    LONGS_EQUAL(1 << 30, multiplyByQuantizedMultiplier(1 << 30, 1 << 30, 2));
    LONGS_EQUAL(kInt32Max, saturatingLeftShift(1 << 30, 2));
    LONGS_EQUAL(kInt32Min, saturatingLeftShift(-(1 << 30) - 1, 1));
    LONGS_EQUAL(-8, saturatingLeftShift(-1, 3));
}

TEST(QuantMath, RequantizeClampsToActivationRange) {
    // ReLU6 with scale 6/255 and zero point -128 is the range [-128, 127]; a narrower one
    // shows the clamp does the activation.
    LONGS_EQUAL(-128, requantize(-1000, 1 << 30, 0, -128, -128, 127));
    LONGS_EQUAL(127, requantize(1000, 1 << 30, 0, -128, -128, 127));
    LONGS_EQUAL(-28, requantize(200, 1 << 30, 0, -128, -128, 127));
    LONGS_EQUAL(20, requantize(200, 1 << 30, 0, 0, -10, 20));
    LONGS_EQUAL(-10, requantize(-200, 1 << 30, 0, 0, -10, 20));
}
