// SPDX-License-Identifier: MIT
// The reference kernels against small cases worked out by hand.
#include "vision/kernels/Reference.hpp"

#include "CppUTest/TestHarness.h"

using namespace vision::kernels;

namespace {
constexpr int32_t kHalf = 1 << 30;  // multiplier 0.5 with shift 0
}

TEST_GROUP(ReferenceKernels){};

TEST(ReferenceKernels, PointwiseConvSubtractsZeroPointAddsBiasAndRequantises) {
    // GIVEN one pixel of 3 channels, input zero point 1, two output channels
    const int8_t in[3] = {3, 1, -1};          // minus zp: 2, 0, -2
    const int8_t w[6] = {1, 2, 3, -4, 5, 6};  // oc0: 2 - 6 = -4; oc1: -8 - 12 = -20
    const int32_t bias[2] = {10, 0};           // acc: 6, -20
    const int32_t mult[2] = {kHalf, kHalf}, shift[2] = {1, 0};  // x1.0, x0.5
    int8_t out[2] = {};
    ConvArgs a;
    a.input = in; a.inShape = {1, 1, 3}; a.inZeroPoint = 1;
    a.output = out; a.outShape = {1, 1, 2}; a.outZeroPoint = -3;
    a.weights = w; a.bias = bias; a.multiplier = mult; a.shift = shift;
    convReference(a, 0, 1);
    // THEN 6 * 1.0 - 3 = 3 and -20 * 0.5 - 3 = -13
    LONGS_EQUAL(3, out[0]);
    LONGS_EQUAL(-13, out[1]);
}

TEST(ReferenceKernels, ThreeByThreeConvTreatsPaddingAsZeroPoint) {
    // GIVEN a 2x2 single-channel image with zero point 5, all-ones 3x3 kernel, SAME padding
    const int8_t in[4] = {6, 7, 8, 9};  // minus zp: 1 2 3 4
    int8_t w[9];
    for (auto& x : w) x = 1;
    const int32_t bias[1] = {0}, mult[1] = {kHalf}, shift[1] = {1};
    int8_t out[4] = {};
    ConvArgs a;
    a.input = in; a.inShape = {2, 2, 1}; a.inZeroPoint = 5;
    a.output = out; a.outShape = {2, 2, 1};
    a.weights = w; a.bias = bias; a.multiplier = mult; a.shift = shift;
    a.kernel = 3; a.padTop = 1; a.padLeft = 1;
    convReference(a, 0, 2);
    // THEN every output sees the whole image (padding adds nothing): 10
    for (int8_t v : out) LONGS_EQUAL(10, v);
    // AND stride 2 on the same image gives one output at (0,0) with pad 0: 1+2+3+4
    a.stride = 2; a.padTop = 0; a.padLeft = 0; a.outShape = {1, 1, 1};
    out[0] = 0;
    convReference(a, 0, 1);
    LONGS_EQUAL(10, out[0]);
}

TEST(ReferenceKernels, RowRangeWritesOnlyThoseRows) {
    const int8_t in[4] = {1, 1, 1, 1};
    const int8_t w[1] = {2};
    const int32_t bias[1] = {0}, mult[1] = {kHalf}, shift[1] = {1};
    int8_t out[4] = {-99, -99, -99, -99};
    ConvArgs a;
    a.input = in; a.inShape = {2, 2, 1}; a.output = out; a.outShape = {2, 2, 1};
    a.weights = w; a.bias = bias; a.multiplier = mult; a.shift = shift;
    convReference(a, 1, 2);
    LONGS_EQUAL(-99, out[0]);
    LONGS_EQUAL(2, out[2]);
}

TEST(ReferenceKernels, DepthwiseKeepsChannelsApartAndClamps) {
    // GIVEN 1x1 image, 2 channels, 3x3 kernel: only the centre tap sees data
    const int8_t in[2] = {10, -10};
    int8_t w[18] = {};
    w[4 * 2 + 0] = 3;   // centre tap, channel 0
    w[4 * 2 + 1] = -2;  // centre tap, channel 1
    const int32_t bias[2] = {1, 0}, mult[2] = {kHalf, kHalf}, shift[2] = {1, 1};
    int8_t out[2] = {};
    ConvArgs a;
    a.input = in; a.inShape = {1, 1, 2}; a.output = out; a.outShape = {1, 1, 2};
    a.weights = w; a.bias = bias; a.multiplier = mult; a.shift = shift;
    a.kernel = 3; a.padTop = 1; a.padLeft = 1; a.actMin = 0; a.actMax = 25;
    depthwiseReference(a, 0, 1);
    LONGS_EQUAL(25, out[0]);  // 31 clamped to 25
    LONGS_EQUAL(20, out[1]);
}

TEST(ReferenceKernels, AddScalesBothInputsToACommonPoint) {
    // GIVEN equal scales: multipliers 0.5 each, output 2^-20 * 2 so the result is a + b
    const int8_t in1[2] = {10, -100}, in2[2] = {5, -100};
    int8_t out[2] = {};
    AddArgs a;
    a.input1 = in1; a.input2 = in2; a.output = out;
    a.input1ZeroPoint = 0; a.input2ZeroPoint = 0; a.outZeroPoint = 1;
    a.leftShift = 20;
    a.multiplier1 = kHalf; a.shift1 = 0; a.multiplier2 = kHalf; a.shift2 = 0;
    a.outMultiplier = kHalf; a.outShift = -18;  // 0.5 * 2^-18 * 2^20 ... = x 2
    addReference(a, 0, 2);
    // (10 + 5) / 2 * 2^20 ... back to 15, + zp 1 = 16; -200 + 1 saturates at -128
    LONGS_EQUAL(16, out[0]);
    LONGS_EQUAL(-128, out[1]);
}
