// SPDX-License-Identifier: MIT
// AVX-512 VNNI convolution, output channels in lanes: per block of 16 output channels the
// weights are repacked as [k/4][16 channels][4] unsigned bytes w + 128 (once, at init; without
// packed weights they are staged on the stack for each group of eight pixels, which is slow and
// only direct kernel tests do), and each pixel's input bytes are broadcast 4 at a time as the
// signed operand of vpdpbusd (one instruction, memory broadcast included, per 64 MACs). The
// exact sum follows from
//   sum((q - zp) * w) = sum((w + 128) * q) - 128 * sum(q) - zp * sum(w),
// all int32 without overflow (the loader bounds the dot length). Requantisation is the 16-lane
// twin of QuantMath.hpp (RequantAvx512.hpp). Built with -mavx512f -mavx512bw -mavx512vnni.
//
// GCC 12's AVX-512 headers trip -Wmaybe-uninitialized on their own _mm512_undefined
// placeholders (GCC bug 105593), so that warning is off for this file only.
#if defined(__GNUC__) && !defined(__clang__)  // Clang has no such warning
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <cstring>

#include "vision/kernels/Taps.hpp"
#include "vision/QuantMath.hpp"
#include "vision/kernels/Reference.hpp"
#include "vision/kernels/x86/RequantAvx512.hpp"
#include "vision/kernels/x86/X86Kernels.hpp"

namespace vision::kernels {
namespace {

constexpr uint32_t kPixels = 8;
constexpr uint32_t kLanes = 16;
constexpr uint32_t kMaxDot = 2048;    // longer dot products go to the AVX2 kernel
constexpr uint32_t kMaxGather = 1152;  // 3x3 x 128 channels gathered per pixel

int32_t sumBytes(const int8_t* q, uint32_t len) noexcept {
    const __m512i ones = _mm512_set1_epi8(1);
    __m512i acc = _mm512_setzero_si512();
    for (uint32_t i = 0; i < len; i += 64) {
        const uint32_t left = len - i;
        const __mmask64 m = left >= 64 ? ~__mmask64{0} : ((__mmask64{1} << left) - 1);
        acc = _mm512_dpbusd_epi32(acc, ones, _mm512_maskz_loadu_epi8(m, q + i));
    }
    return _mm512_reduce_add_epi32(acc);
}

// One block of 16 output channels as staged: int32 offset[16] (bias - zp * sum(w)),
// multiplier[16] and shift[16], then unsigned bytes w + 128 as [k/4][16][4]. Lanes past the
// last output channel repeat it (their bytes are never stored).
constexpr size_t kHeaderBytes = 3 * kLanes * sizeof(int32_t);
size_t blockBytes(uint32_t len) noexcept { return kHeaderBytes + size_t{(len + 3) / 4} * 64; }

void packBlock(const ConvArgs& a, uint32_t oc0, uint32_t len, uint8_t* dst) noexcept {
    const uint32_t outC = a.outShape.c;
    const uint32_t channels = outC - oc0 < kLanes ? outC - oc0 : kLanes;
    uint8_t* packed = dst + kHeaderBytes;
    std::memset(packed, 0, blockBytes(len) - kHeaderBytes);
    int32_t header[3][kLanes];
    for (uint32_t o = 0; o < kLanes; ++o) {
        const uint32_t oc = oc0 + (o < channels ? o : channels - 1);
        const int8_t* w = a.weights + size_t{oc} * len;
        int32_t sum = 0;
        for (uint32_t k = 0; k < len; ++k) {
            packed[(k / 4) * 64 + o * 4 + k % 4] = static_cast<uint8_t>(w[k] + 128);
            sum += w[k];
        }
        header[0][o] = a.bias[oc] - a.inZeroPoint * sum;
        header[1][o] = a.multiplier[oc];
        header[2][o] = a.shift[oc];
    }
    std::memcpy(dst, header, sizeof header);
}

// The last (short) group of a dot product, zero-filled; constant-size copies, so no library
// call in the pixel loop.
int32_t load4(const int8_t* p, uint32_t available) noexcept {
    int32_t v = 0;
    switch (available) {
        case 1: std::memcpy(&v, p, 1); break;
        case 2: std::memcpy(&v, p, 2); break;
        case 3: std::memcpy(&v, p, 3); break;
        default: std::memcpy(&v, p, 4); break;
    }
    return v;
}

// Eight pixels (patch starts, with 128 * sum(q) of each in `correction`) through one block;
// writes the `store` channels of count <= 8 pixels.
void runBlock(const ConvArgs& a, const uint8_t* block, const int8_t* const* patch,
              const __m512i* correction, uint32_t count, uint32_t len, int8_t* out,
              __mmask16 store) noexcept {
    const __m512i offset = _mm512_loadu_si512(block);
    const avx512::Requant q = avx512::makeRequant(_mm512_loadu_si512(block + 64),
                                                  _mm512_loadu_si512(block + 128), a.outZeroPoint,
                                                  a.actMin, a.actMax);
    const uint8_t* packed = block + kHeaderBytes;
    // The pixel loops are unrolled so that the eight accumulators live in registers (left
    // as a loop, GCC keeps them on the stack and stores each after every vpdpbusd).
    __m512i acc[kPixels];
#pragma GCC unroll 8
    for (uint32_t p = 0; p < kPixels; ++p) acc[p] = _mm512_sub_epi32(offset, correction[p]);
    const uint32_t full = len / 4;
    for (uint32_t g = 0; g < full; ++g) {
        const __m512i w = _mm512_loadu_si512(packed + size_t{g} * 64);
#pragma GCC unroll 8
        for (uint32_t p = 0; p < kPixels; ++p) {
            int32_t x;
            std::memcpy(&x, patch[p] + 4 * g, 4);
            acc[p] = _mm512_dpbusd_epi32(acc[p], w, _mm512_set1_epi32(x));
        }
    }
    if (full * 4 < len) {
        const __m512i w = _mm512_loadu_si512(packed + size_t{full} * 64);
#pragma GCC unroll 8
        for (uint32_t p = 0; p < kPixels; ++p)
            acc[p] = _mm512_dpbusd_epi32(acc[p], w, _mm512_set1_epi32(load4(patch[p] + 4 * full, len - 4 * full)));
    }
    const size_t outC = a.outShape.c;
#pragma GCC unroll 8
    for (uint32_t p = 0; p < kPixels; ++p)
        if (p < count)
            _mm512_mask_cvtsepi32_storeu_epi8(out + p * outC, store, avx512::requantize(acc[p], q));
}

}  // namespace

size_t convPackedBytesVnni(const ConvArgs& a) noexcept {
    const uint32_t len = uint32_t{a.kernel} * a.kernel * a.inShape.c;
    if (len > kMaxDot || (a.kernel != 1 && len > kMaxGather)) return convPackedBytesAvx2(a);
    return size_t{(a.outShape.c + kLanes - 1u) / kLanes} * blockBytes(len);
}

void convPackVnni(const ConvArgs& a, uint8_t* dst) noexcept {
    const uint32_t len = uint32_t{a.kernel} * a.kernel * a.inShape.c;
    if (len > kMaxDot || (a.kernel != 1 && len > kMaxGather)) return convPackAvx2(a, dst);
    for (uint32_t oc = 0; oc < a.outShape.c; oc += kLanes, dst += blockBytes(len))
        packBlock(a, oc, len, dst);
}

// Pixels outermost, eight at a time: each patch is gathered and summed once, then runs through
// every block of output channels (packed weights stay in L1 for the model's layer sizes).
void convVnni(const ConvArgs& a, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    const uint32_t k = a.kernel, inC = a.inShape.c, outW = a.outShape.w, outC = a.outShape.c;
    const uint32_t len = k * k * inC;
    if (len > kMaxDot || (k != 1 && len > kMaxGather)) {
        convAvx2(a, rowBegin, rowEnd);  // packed (if at all) by convPackAvx2, see above
        return;
    }
    alignas(64) int8_t scratch[kPixels][kMaxGather];
    alignas(64) uint8_t stage[kHeaderBytes + kMaxDot / 4 * 64];
    const uint32_t first = rowBegin * outW, last = rowEnd * outW;
    uint32_t oy = rowBegin, ox = 0;  // the next pixel's position (no division per pixel)
    for (uint32_t pix = first; pix < last; pix += kPixels) {
        const uint32_t count = last - pix < kPixels ? last - pix : kPixels;
        const int8_t* patch[kPixels];
        __m512i correction[kPixels];
        for (uint32_t j = 0; j < kPixels; ++j) {
            if (j >= count) {  // a short last group repeats its last pixel (never stored)
                patch[j] = patch[count - 1];
                correction[j] = correction[count - 1];
                continue;
            }
            if (k == 1) {
                patch[j] = a.input + (size_t{oy} * a.stride * a.inShape.w + size_t{ox} * a.stride) * inC;
            } else {
                gatherPatch(a, oy, ox, scratch[j]);
                patch[j] = scratch[j];
            }
            correction[j] = _mm512_set1_epi32(128 * sumBytes(patch[j], len));
            if (++ox == outW) {
                ox = 0;
                ++oy;
            }
        }
        for (uint32_t oc = 0; oc < outC; oc += kLanes) {
            const uint8_t* block = stage;
            if (a.packed != nullptr)
                block = a.packed + size_t{oc / kLanes} * blockBytes(len);
            else
                packBlock(a, oc, len, stage);
            const uint32_t channels = outC - oc < kLanes ? outC - oc : kLanes;
            runBlock(a, block, patch, correction, count, len, a.output + size_t{pix} * outC + oc,
                     static_cast<__mmask16>((1u << channels) - 1u));
        }
    }
}

const KernelSet& vnniKernels() noexcept {
    static constexpr KernelSet kSet{"avx512-vnni", convVnni, depthwiseAvx512, addAvx2,
                                    convPackedBytesVnni, convPackVnni};
    return kSet;
}

}  // namespace vision::kernels
