// SPDX-License-Identifier: MIT
// AVX2 convolution with output channels in lanes: per block of 16 output channels the weights
// are repacked (on the stack, per call) as int16 pairs [k/2][16 channels][2]; each pixel's
// patch is widened to int16 once, and every pair of its inputs is broadcast into vpmaddwd
// against the packed weights, so no horizontal sums are needed. Exact integer arithmetic:
//   sum((q - zp) * w) = sum(q * w) - zp * sum(w).
// Dot products longer than the stack stage go to convAvx2Long. Built with -mavx2 -mfma.
#include <cstring>

#include "vision/QuantMath.hpp"
#include "vision/kernels/x86/RequantAvx2.hpp"
#include "vision/kernels/x86/X86Kernels.hpp"

namespace vision::kernels {
namespace {

constexpr uint32_t kPixels = 4;
constexpr uint32_t kLanes = 16;
constexpr uint32_t kMaxDot = 1024;  // pairs x 16 channels x 2 x int16 = 32 KB of stage

// One block of 16 output channels as staged: int32 offset[16] (bias - zp * sum(w)), then
// int16 weights [pairs][16][2].
constexpr size_t kOffsetBytes = kLanes * sizeof(int32_t);
size_t blockBytes(uint32_t len) noexcept { return kOffsetBytes + size_t{(len + 1) / 2} * kLanes * 4; }

void packBlock(const ConvArgs& a, uint32_t oc0, uint32_t len, uint8_t* dst) noexcept {
    const uint32_t outC = a.outShape.c;
    const uint32_t channels = outC - oc0 < kLanes ? outC - oc0 : kLanes;
    int32_t offset[kLanes];
    int16_t* packed = reinterpret_cast<int16_t*>(dst + kOffsetBytes);
    std::memset(packed, 0, blockBytes(len) - kOffsetBytes);
    for (uint32_t o = 0; o < kLanes; ++o) {
        const uint32_t oc = oc0 + (o < channels ? o : channels - 1);
        const int8_t* w = a.weights + size_t{oc} * len;
        int32_t sum = 0;
        for (uint32_t k = 0; k < len; ++k) {
            packed[(k / 2) * kLanes * 2 + o * 2 + k % 2] = w[k];
            sum += w[k];
        }
        offset[o] = a.bias[oc] - a.inZeroPoint * sum;
    }
    std::memcpy(dst, offset, sizeof offset);
}

struct BlockQuant {
    avx2::Requant low, high;
    uint32_t channels;
};

BlockQuant blockQuant(const ConvArgs& a, uint32_t oc0) noexcept {
    const uint32_t outC = a.outShape.c;
    BlockQuant q;
    q.channels = outC - oc0 < kLanes ? outC - oc0 : kLanes;
    alignas(32) int32_t mult[kLanes], shift[kLanes];
    for (uint32_t o = 0; o < kLanes; ++o) {
        const uint32_t oc = oc0 + (o < q.channels ? o : q.channels - 1);
        mult[o] = a.multiplier[oc];
        shift[o] = a.shift[oc];
    }
    const auto v = [](const int32_t* p) { return _mm256_load_si256(reinterpret_cast<const __m256i*>(p)); };
    q.low = avx2::makeRequant(v(mult), v(shift), a.outZeroPoint, a.actMin, a.actMax);
    q.high = avx2::makeRequant(v(mult + 8), v(shift + 8), a.outZeroPoint, a.actMin, a.actMax);
    return q;
}

// Input patch of one pixel as int16, zero-padded to an even length. Padding positions of a
// KxK window hold the zero point, so they cancel in the zp * sum(w) correction.
void widenPatch(const ConvArgs& a, uint32_t oy, uint32_t ox, int16_t* dst) noexcept {
    const int32_t k = a.kernel, inC = a.inShape.c;
    const int32_t y0 = static_cast<int32_t>(oy) * a.stride - a.padTop;
    const int32_t x0 = static_cast<int32_t>(ox) * a.stride - a.padLeft;
    for (int32_t ky = 0; ky < k; ++ky) {
        for (int32_t kx = 0; kx < k; ++kx, dst += inC) {
            const int32_t y = y0 + ky, x = x0 + kx;
            const bool inside = y >= 0 && y < a.inShape.h && x >= 0 && x < a.inShape.w;
            const int8_t* src = a.input + (inside ? static_cast<size_t>((y * a.inShape.w + x) * inC) : 0);
            int32_t c = 0;
            if (inside) {
                for (; c + 16 <= inC; c += 16)
                    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + c),
                                        _mm256_cvtepi8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(src + c))));
                for (; c < inC; ++c) dst[c] = src[c];
            } else {
                for (; c < inC; ++c) dst[c] = static_cast<int16_t>(a.inZeroPoint);
            }
        }
    }
    *dst = 0;  // the odd tail's partner
}

void runPixels(const uint8_t* block, const BlockQuant& b, const int16_t (*patch)[kMaxDot + 2],
               uint32_t count, uint32_t len, int8_t* out, uint32_t outC) noexcept {
    __m256i lo[kPixels], hi[kPixels];
    const __m256i offLo = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(block));
    const __m256i offHi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(block + 32));
    const int16_t* packed = reinterpret_cast<const int16_t*>(block + kOffsetBytes);
    // The pixel loops are unrolled so that the accumulators live in registers (left as a
    // loop, GCC keeps them on the stack and stores them after every vpmaddwd).
#pragma GCC unroll 4
    for (uint32_t p = 0; p < kPixels; ++p) {
        lo[p] = offLo;
        hi[p] = offHi;
    }
    const uint32_t pairs = (len + 1) / 2;
    for (uint32_t g = 0; g < pairs; ++g) {
        const int16_t* w = packed + size_t{g} * kLanes * 2;
        const __m256i w0 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(w));
        const __m256i w1 = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(w + 16));
#pragma GCC unroll 4
        for (uint32_t p = 0; p < kPixels; ++p) {
            int32_t pair;
            std::memcpy(&pair, patch[p] + 2 * g, sizeof pair);
            const __m256i x = _mm256_set1_epi32(pair);
            lo[p] = _mm256_add_epi32(lo[p], _mm256_madd_epi16(x, w0));
            hi[p] = _mm256_add_epi32(hi[p], _mm256_madd_epi16(x, w1));
        }
    }
    for (uint32_t p = 0; p < count; ++p) {
        const __m128i l = avx2::packToInt8(avx2::requantize(lo[p], b.low));
        const __m128i h = avx2::packToInt8(avx2::requantize(hi[p], b.high));
        alignas(16) int8_t bytes[16];
        _mm_store_si128(reinterpret_cast<__m128i*>(bytes), _mm_unpacklo_epi64(l, h));
        std::memcpy(out + size_t{p} * outC, bytes, b.channels);
    }
}

}  // namespace

size_t convPackedBytesAvx2(const ConvArgs& a) noexcept {
    const uint32_t len = uint32_t{a.kernel} * a.kernel * a.inShape.c;
    if (len > kMaxDot) return 0;
    return size_t{(a.outShape.c + kLanes - 1u) / kLanes} * blockBytes(len);
}

void convPackAvx2(const ConvArgs& a, uint8_t* dst) noexcept {
    const uint32_t len = uint32_t{a.kernel} * a.kernel * a.inShape.c;
    if (len > kMaxDot) return;  // convAvx2Long uses the weights as they are
    for (uint32_t oc = 0; oc < a.outShape.c; oc += kLanes, dst += blockBytes(len))
        packBlock(a, oc, len, dst);
}

void convAvx2(const ConvArgs& a, uint32_t rowBegin, uint32_t rowEnd) noexcept {
    const uint32_t outW = a.outShape.w, outC = a.outShape.c;
    const uint32_t len = uint32_t{a.kernel} * a.kernel * a.inShape.c;
    if (len > kMaxDot) {
        convAvx2Long(a, rowBegin, rowEnd);
        return;
    }
    alignas(32) int16_t patch[kPixels][kMaxDot + 2];
    alignas(64) uint8_t stage[kOffsetBytes + kMaxDot / 2 * kLanes * 4];
    const uint32_t first = rowBegin * outW, last = rowEnd * outW;
    for (uint32_t oc = 0; oc < outC; oc += kLanes) {
        const uint8_t* block = stage;
        if (a.packed != nullptr)
            block = a.packed + size_t{oc / kLanes} * blockBytes(len);
        else
            packBlock(a, oc, len, stage);
        const BlockQuant q = blockQuant(a, oc);
        for (uint32_t pix = first; pix < last; pix += kPixels) {
            const uint32_t count = last - pix < kPixels ? last - pix : kPixels;
            for (uint32_t j = 0; j < kPixels; ++j) {
                const uint32_t p = pix + (j < count ? j : count - 1);  // repeat the last pixel
                widenPatch(a, p / outW, p % outW, patch[j]);
            }
            runPixels(block, q, patch, count, len, a.output + size_t{pix} * outC + oc, outC);
        }
    }
}

}  // namespace vision::kernels
