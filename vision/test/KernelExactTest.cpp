// SPDX-License-Identifier: MIT
// Every optimised kernel set this machine runs must give the reference set's bits: on random
// shapes (odd channel counts reach every tail path), random zero points, clamps and multipliers
// (left shifts and saturation included), row sub-ranges, and on a whole small model.
#include <algorithm>
#include <cstring>
#include <vector>

#include "CppUTest/TestHarness.h"
#include "vision/Engine.hpp"
#include "vision/ModelLoader.hpp"
#include "vision/kernels/Reference.hpp"
#include "vision/test/BlobBuilder.hpp"

using namespace vision;
using namespace vision::kernels;

namespace {

struct Rng {
    uint32_t s;
    uint32_t next() { return s = s * 1664525u + 1013904223u, s >> 8; }
    int32_t range(int32_t lo, int32_t hi) {
        return lo + static_cast<int32_t>(next() % static_cast<uint32_t>(hi - lo + 1));
    }
};

struct ConvCase {
    std::vector<int8_t> in, w;
    std::vector<int32_t> bias, mult, shift;
    ConvArgs args;
};

void randomQuant(Rng& r, ConvCase& c, uint16_t channels) {
    for (uint16_t o = 0; o < channels; ++o) {
        c.bias.push_back(r.range(-(1 << 20), 1 << 20));
        const int32_t kind = r.range(0, 15);
        c.mult.push_back(kind == 0 ? 0x7FFFFFFF : (kind == 1 ? 0 : r.range(1 << 30, 0x7FFFFFFF)));
        c.shift.push_back(kind == 2 ? r.range(1, 6) : (kind == 3 ? 30 : r.range(-14, -4)));
    }
}

ConvCase randomConv(Rng& r, bool depthwise, int32_t maxC, int32_t maxHw) {
    ConvCase c;
    ConvArgs& a = c.args;
    a.kernel = r.range(0, 2) == 0 ? 1 : 3;
    a.stride = static_cast<uint8_t>(r.range(1, 2));
    a.inShape = {static_cast<uint16_t>(r.range(1, maxHw)), static_cast<uint16_t>(r.range(1, maxHw)),
                 static_cast<uint16_t>(r.range(1, maxC))};
    const uint16_t outC = depthwise ? a.inShape.c : static_cast<uint16_t>(r.range(1, maxC));
    a.outShape = {static_cast<uint16_t>((a.inShape.h + a.stride - 1) / a.stride),
                  static_cast<uint16_t>((a.inShape.w + a.stride - 1) / a.stride), outC};
    a.padTop = samePaddingBefore(a.inShape.h, a.outShape.h, a.kernel, a.stride);
    a.padLeft = samePaddingBefore(a.inShape.w, a.outShape.w, a.kernel, a.stride);
    a.inZeroPoint = r.range(-128, 127);
    a.outZeroPoint = r.range(-128, 127);
    a.actMin = r.range(-128, 0);
    a.actMax = r.range(a.actMin, 127);
    c.in.resize(a.inShape.elements());
    for (auto& v : c.in) v = static_cast<int8_t>(r.range(-128, 127));
    const size_t taps = size_t{a.kernel} * a.kernel;
    c.w.resize(depthwise ? taps * outC : taps * a.inShape.c * outC);
    for (auto& v : c.w) v = static_cast<int8_t>(r.range(-128, 127));
    randomQuant(r, c, outC);
    a.input = c.in.data();
    a.weights = c.w.data();
    a.bias = c.bias.data();
    a.multiplier = c.mult.data();
    a.shift = c.shift.data();
    return c;
}

// Runs `fn` and the reference over a random row sub-range; when the set repacks weights, the
// kernel runs both with its packed weights and with its per-call staging.
void expectSameConv(const KernelSet* set, ConvFn fn, ConvFn ref, ConvCase& c, Rng& r,
                    const char* name) {
    const size_t n = c.args.outShape.elements();
    std::vector<int8_t> want(n, 0x55), got(n, 0x55);
    const uint32_t rows = c.args.outShape.h;
    const uint32_t begin = static_cast<uint32_t>(r.range(0, static_cast<int32_t>(rows) - 1));
    const uint32_t end = static_cast<uint32_t>(r.range(static_cast<int32_t>(begin) + 1,
                                                       static_cast<int32_t>(rows)));
    ConvArgs a = c.args;
    a.output = want.data();
    ref(a, begin, end);
    a.output = got.data();
    fn(a, begin, end);
    CHECK_TEXT(want == got, name);
    if (set == nullptr || set->convPackedBytes == nullptr) return;
    const size_t bytes = set->convPackedBytes(a);
    if (bytes == 0) return;
    std::vector<uint8_t> packed(bytes + 1);
    set->convPack(a, packed.data() + 1);  // deliberately misaligned: kernels load unaligned
    a.packed = packed.data() + 1;
    std::fill(got.begin(), got.end(), int8_t{0x55});
    fn(a, begin, end);
    CHECK_TEXT(want == got, name);
}

void forEachOptimisedSet(void (*check)(const KernelSet&)) {
    const KernelSet* sets[4];
    const size_t n = availableKernels(sets, 4);
    CHECK(n >= 1);
    CHECK(sets[0] == &referenceKernels());
    for (size_t i = 1; i < n; ++i) check(*sets[i]);
}

void checkConvSet(const KernelSet& set) {
    Rng r{2024};
    for (int i = 0; i < 300; ++i) {
        ConvCase c = randomConv(r, false, i < 200 ? 40 : 140, i < 200 ? 9 : 5);
        expectSameConv(&set, set.conv, convReference, c, r, set.name);
    }
}

// Long dot products (1x1 over ~2000 channels) reach the kernels' fallbacks for big patches.
void checkLongConvSet(const KernelSet& set) {
    Rng r{4242};
    for (int i = 0; i < 12; ++i) {
        ConvCase c = randomConv(r, false, 20, 3);
        ConvArgs& a = c.args;
        a.kernel = 1;
        a.padTop = a.padLeft = 0;
        a.inShape.c = static_cast<uint16_t>(r.range(900, 2200));
        c.in.resize(a.inShape.elements());
        for (auto& v : c.in) v = static_cast<int8_t>(r.range(-128, 127));
        c.w.resize(size_t{a.inShape.c} * a.outShape.c);
        for (auto& v : c.w) v = static_cast<int8_t>(r.range(-128, 127));
        a.input = c.in.data();
        a.weights = c.w.data();
        expectSameConv(&set, set.conv, convReference, c, r, set.name);
    }
}

void checkDepthwiseSet(const KernelSet& set) {
    Rng r{77};
    for (int i = 0; i < 300; ++i) {
        ConvCase c = randomConv(r, true, i < 200 ? 40 : 300, 9);
        expectSameConv(nullptr, set.depthwise, depthwiseReference, c, r, set.name);
    }
}

void checkAddSet(const KernelSet& set) {
    Rng r{5};
    for (int i = 0; i < 200; ++i) {
        const size_t n = static_cast<size_t>(r.range(1, 300));
        std::vector<int8_t> x(n), y(n), want(n), got(n);
        for (size_t k = 0; k < n; ++k) {
            x[k] = static_cast<int8_t>(r.range(-128, 127));
            y[k] = static_cast<int8_t>(r.range(-128, 127));
        }
        AddArgs a;
        a.input1 = x.data(); a.input2 = y.data();
        a.input1ZeroPoint = r.range(-128, 127); a.input2ZeroPoint = r.range(-128, 127);
        a.outZeroPoint = r.range(-128, 127);
        a.leftShift = r.range(0, 22);
        a.multiplier1 = r.range(1 << 30, 0x7FFFFFFF); a.shift1 = r.range(-4, 0);
        a.multiplier2 = r.range(1 << 30, 0x7FFFFFFF); a.shift2 = r.range(-4, 0);
        a.outMultiplier = r.range(1 << 30, 0x7FFFFFFF); a.outShift = -a.leftShift + r.range(-3, 1);
        if (a.outShift > 0) a.outShift = 0;
        a.actMin = r.range(-128, 0); a.actMax = r.range(a.actMin, 127);
        const size_t begin = static_cast<size_t>(r.range(0, static_cast<int32_t>(n) - 1));
        a.output = want.data();
        addReference(a, begin, n);
        a.output = got.data();
        set.add(a, begin, n);
        CHECK_TEXT(std::memcmp(want.data() + begin, got.data() + begin, n - begin) == 0, set.name);
    }
}

Model g_model;
alignas(16) uint8_t g_arenaA[64 * 1024];
alignas(16) uint8_t g_arenaB[64 * 1024];

void checkSmallModel(const KernelSet& set) {
    const std::vector<uint8_t> blob = test::BlobBuilder::smallSsd(99).build();
    ErrorText e;
    CHECK(loadModel(common::ConstByteSpan(blob.data(), blob.size()), g_model, e) ==
          common::Status::kOk);
    static Engine ref, opt;
    CHECK(ref.init(g_model, common::ByteSpan(g_arenaA, sizeof g_arenaA), referenceKernels(), e) ==
          common::Status::kOk);
    CHECK(opt.init(g_model, common::ByteSpan(g_arenaB, sizeof g_arenaB), set, e, 500) ==
          common::Status::kOk);
    Rng r{31};
    for (int8_t& q : ref.input()) q = static_cast<int8_t>(r.range(-128, 127));
    std::memcpy(opt.input().data(), ref.input().data(), ref.input().size());
    ref.runToEnd();
    opt.runToEnd();
    for (uint16_t t : {g_model.boxTensor, g_model.scoreTensor}) {
        const size_t n = g_model.tensors[t].shape.elements();
        CHECK_TEXT(std::memcmp(ref.tensorData(t), opt.tensorData(t), n) == 0, set.name);
    }
}

}  // namespace

TEST_GROUP(KernelExact){};

TEST(KernelExact, ConvMatchesReferenceOnRandomShapes) { forEachOptimisedSet(checkConvSet); }
TEST(KernelExact, ConvMatchesReferenceOnLongDotProducts) { forEachOptimisedSet(checkLongConvSet); }
TEST(KernelExact, DepthwiseMatchesReferenceOnRandomShapes) { forEachOptimisedSet(checkDepthwiseSet); }
TEST(KernelExact, AddMatchesReferenceOnRandomShapes) { forEachOptimisedSet(checkAddSet); }
TEST(KernelExact, SmallModelMatchesReference) { forEachOptimisedSet(checkSmallModel); }

TEST(KernelExact, BestSetIsOneOfTheAvailable) {
    const KernelSet* sets[4];
    const size_t n = availableKernels(sets, 4);
    bool found = false;
    for (size_t i = 0; i < n; ++i) found = found || sets[i] == &bestKernels();
    CHECK(found);
}
