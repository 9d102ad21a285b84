// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "vision/kernels/KernelTypes.hpp"

// Scalar window helpers shared by the optimised kernels. They are `static` on purpose: each
// kernel file is compiled for its own instruction set (-mavx2, -mavx512vnni, NEON), and an inline
// function with external linkage would let the linker keep one ISA's copy for all of them — an
// AVX-512 copy called on an AVX2-only CPU. Internal linkage gives every file its own copy.
namespace vision::kernels {

// The k x k input window of output pixel (oy, ox) gathered into dst, row by row, padding filled
// with the input zero point (which dequantises to 0).
static inline void gatherPatch(const ConvArgs& a, uint32_t oy, uint32_t ox, int8_t* dst) noexcept {
    const int32_t k = a.kernel, inC = a.inShape.c;
    const int32_t y0 = static_cast<int32_t>(oy) * a.stride - a.padTop;
    const int32_t x0 = static_cast<int32_t>(ox) * a.stride - a.padLeft;
    const bool columnsInside = x0 >= 0 && x0 + k <= a.inShape.w;
    for (int32_t ky = 0; ky < k; ++ky) {
        const int32_t y = y0 + ky;
        if (columnsInside && y >= 0 && y < a.inShape.h) {  // the window's row is contiguous in HWC
            std::memcpy(dst, a.input + static_cast<size_t>((y * a.inShape.w + x0) * inC),
                        static_cast<size_t>(k * inC));
            dst += k * inC;
            continue;
        }
        for (int32_t kx = 0; kx < k; ++kx, dst += inC) {
            const int32_t x = x0 + kx;
            if (y < 0 || y >= a.inShape.h || x < 0 || x >= a.inShape.w) {
                std::memset(dst, a.inZeroPoint, static_cast<size_t>(inC));
                continue;
            }
            std::memcpy(dst, a.input + static_cast<size_t>((y * a.inShape.w + x) * inC),
                        static_cast<size_t>(inC));
        }
    }
}

// The bias of `count` depthwise channels from ch with the input zero point folded in, for
// windows that lie wholly inside the input: sum((q - zp) w) = sum(q w) - zp sum(w), so the
// pixel loop multiplies raw inputs. Wrapping int32 arithmetic: the same modular sum the
// kernels' lane adds give, whatever the bias.
static inline void foldZeroPoint(const ConvArgs& a, uint32_t ch, uint32_t count, int32_t* out) noexcept {
    const uint32_t taps = static_cast<uint32_t>(a.kernel) * a.kernel, c = a.inShape.c;
    for (uint32_t i = 0; i < count; ++i) {
        int32_t sum_w = 0;
        for (uint32_t t = 0; t < taps; ++t) sum_w += a.weights[size_t{t} * c + ch + i];
        out[i] = static_cast<int32_t>(static_cast<uint32_t>(a.bias[ch + i]) -
                                      static_cast<uint32_t>(a.inZeroPoint) * static_cast<uint32_t>(sum_w));
    }
}

// One depthwise accumulator: channel ch of the window whose top-left input pixel is (y0, x0),
// bias included, taps outside the input skipped.
static inline int32_t scalarDepthwise(const ConvArgs& a, int32_t y0, int32_t x0, uint32_t ch) noexcept {
    const int32_t k = a.kernel, c = a.inShape.c;
    int32_t acc = a.bias[ch];
    for (int32_t ky = 0; ky < k; ++ky) {
        const int32_t y = y0 + ky;
        if (y < 0 || y >= a.inShape.h) continue;
        for (int32_t kx = 0; kx < k; ++kx) {
            const int32_t x = x0 + kx;
            if (x < 0 || x >= a.inShape.w) continue;
            const int32_t q = a.input[static_cast<size_t>((y * a.inShape.w + x) * c) + ch];
            acc += (q - a.inZeroPoint) * a.weights[static_cast<size_t>((ky * k + kx) * c) + ch];
        }
    }
    return acc;
}

}  // namespace vision::kernels
