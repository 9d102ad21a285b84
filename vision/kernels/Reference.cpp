// SPDX-License-Identifier: MIT
#include "vision/kernels/Reference.hpp"

#include "vision/QuantMath.hpp"

namespace vision::kernels {
namespace {
// Index arithmetic is done in int32 (tensors are far below 2^31 elements) and converted once.
constexpr size_t at(int32_t i) noexcept { return static_cast<size_t>(i); }
}  // namespace

void convReference(const ConvArgs& a, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    const int32_t k = a.kernel;
    const int32_t inH = a.inShape.h, inW = a.inShape.w, inC = a.inShape.c;
    const uint32_t outW = a.outShape.w, outC = a.outShape.c;
    for (uint32_t oy = rowBegin; oy < rowEnd; ++oy) {
        for (uint32_t ox = 0; ox < outW; ++ox) {
            const int32_t y0 = static_cast<int32_t>(oy) * a.stride - a.padTop;
            const int32_t x0 = static_cast<int32_t>(ox) * a.stride - a.padLeft;
            int8_t* out = a.output + (static_cast<size_t>(oy) * outW + ox) * outC;
            for (uint32_t oc = 0; oc < outC; ++oc) {
                int32_t acc = a.bias[oc];
                const int8_t* w = a.weights + at(static_cast<int32_t>(oc) * k * k * inC);
                for (int32_t ky = 0; ky < k; ++ky) {
                    const int32_t y = y0 + ky;
                    if (y < 0 || y >= inH) continue;  // padding contributes (zp - zp) * w = 0
                    for (int32_t kx = 0; kx < k; ++kx) {
                        const int32_t x = x0 + kx;
                        if (x < 0 || x >= inW) continue;
                        const int8_t* in = a.input + at((y * inW + x) * inC);
                        const int8_t* wk = w + at((ky * k + kx) * inC);
                        for (int32_t ic = 0; ic < inC; ++ic)
                            acc += (in[ic] - a.inZeroPoint) * wk[ic];
                    }
                }
                out[oc] = requantize(acc, a.multiplier[oc], a.shift[oc], a.outZeroPoint, a.actMin,
                                     a.actMax);
            }
        }
    }
}

void depthwiseReference(const ConvArgs& a, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    const int32_t k = a.kernel;
    const int32_t inH = a.inShape.h, inW = a.inShape.w;
    const uint32_t outW = a.outShape.w;
    const int32_t c = a.outShape.c;
    for (uint32_t oy = rowBegin; oy < rowEnd; ++oy) {
        for (uint32_t ox = 0; ox < outW; ++ox) {
            const int32_t y0 = static_cast<int32_t>(oy) * a.stride - a.padTop;
            const int32_t x0 = static_cast<int32_t>(ox) * a.stride - a.padLeft;
            int8_t* out = a.output + (static_cast<size_t>(oy) * outW + ox) * at(c);
            for (int32_t ch = 0; ch < c; ++ch) {
                int32_t acc = a.bias[ch];
                for (int32_t ky = 0; ky < k; ++ky) {
                    const int32_t y = y0 + ky;
                    if (y < 0 || y >= inH) continue;
                    for (int32_t kx = 0; kx < k; ++kx) {
                        const int32_t x = x0 + kx;
                        if (x < 0 || x >= inW) continue;
                        const int32_t q = a.input[at((y * inW + x) * c + ch)];
                        const int32_t w = a.weights[at((ky * k + kx) * c + ch)];
                        acc += (q - a.inZeroPoint) * w;
                    }
                }
                out[ch] = requantize(acc, a.multiplier[ch], a.shift[ch], a.outZeroPoint, a.actMin,
                                     a.actMax);
            }
        }
    }
}

void addReference(const AddArgs& a, size_t begin, size_t end) noexcept {
    for (size_t i = begin; i < end; ++i) {
        const int32_t v1 = (a.input1[i] - a.input1ZeroPoint) * (1 << a.leftShift);
        const int32_t v2 = (a.input2[i] - a.input2ZeroPoint) * (1 << a.leftShift);
        const int32_t s1 = multiplyByQuantizedMultiplier(v1, a.multiplier1, a.shift1);
        const int32_t s2 = multiplyByQuantizedMultiplier(v2, a.multiplier2, a.shift2);
        a.output[i] = requantize(s1 + s2, a.outMultiplier, a.outShift, a.outZeroPoint, a.actMin,
                                 a.actMax);
    }
}

const KernelSet& referenceKernels() noexcept {
    static constexpr KernelSet kSet{"reference", convReference, depthwiseReference, addReference};
    return kSet;
}

}  // namespace vision::kernels
