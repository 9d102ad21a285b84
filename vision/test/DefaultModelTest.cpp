// SPDX-License-Identifier: MIT
// The embedded default model: it loads, meets the MAC and memory targets, and every optimised
// kernel set reproduces the reference bits over the whole network.
#include <cstring>

#include "CppUTest/TestHarness.h"
#include "vision/Crc32.hpp"
#include "vision/DefaultModel.hpp"
#include "vision/Engine.hpp"
#include "vision/ModelLoader.hpp"
#include "vision/kernels/Reference.hpp"

using namespace vision;

namespace {
Model g_model;
constexpr size_t kArenaBytes = 4u << 20;
alignas(16) uint8_t g_arenaRef[kArenaBytes];
alignas(16) uint8_t g_arenaOpt[kArenaBytes];
Engine g_ref;
Engine g_opt;
constexpr uint32_t kGoldenOutputCrc = 0x9A0C2B2Eu;  // models/kestrel-drone.kmodel (re-pin with the model)

void loadDefault() {
    ErrorText e;
    const common::Status s = loadModel(defaultModelBlob(), g_model, e);
    STRCMP_EQUAL("", e.text());
    CHECK(s == common::Status::kOk);
}

void fill(Engine& e, uint32_t seed) {
    for (int8_t& q : e.input()) {
        seed = seed * 1664525u + 1013904223u;
        q = static_cast<int8_t>(static_cast<int32_t>(seed >> 24) - 128);
    }
}
}  // namespace

TEST_GROUP(DefaultModel){void setup() override { loadDefault(); }};

TEST(DefaultModel, IsAnSsdOfTheRealInputShapeWithinTheMacBudget) {
    const Shape in = g_model.tensors[g_model.inputTensor].shape;
    // 448x336: trained at 320x240, run on 0.7 of the camera's pixels (tools/train/README.md)
    LONGS_EQUAL(336, in.h);
    LONGS_EQUAL(448, in.w);
    LONGS_EQUAL(3, in.c);
    CHECK(g_model.macs <= 300000000u);
    CHECK(g_model.macs >= 50000000u);  // a real backbone, not a toy
    LONGS_EQUAL(2, g_model.numClasses);  // background, drone (birds are negatives)
    STRCMP_EQUAL("drone", g_model.classes[1].name);
    CHECK(g_model.classes[1].width_m > 0.0f);
}

TEST(DefaultModel, ArenaAndWeightsFitTheMemoryTarget) {
    ErrorText e;
    CHECK(g_ref.init(g_model, common::ByteSpan(g_arenaRef, kArenaBytes),
                     kernels::referenceKernels(), e) == common::Status::kOk);
    // 8 MB covers arena + frame ring + weights; leave the ring (2 x 640x480 RGB) 2 MB.
    CHECK(g_ref.arenaBytesNeeded() + defaultModelBlob().size() <= 6u << 20);
}

TEST(DefaultModel, EveryOptimisedSetMatchesTheReferenceBitForBit) {
    ErrorText e;
    CHECK(g_ref.init(g_model, common::ByteSpan(g_arenaRef, kArenaBytes),
                     kernels::referenceKernels(), e) == common::Status::kOk);
    fill(g_ref, 42);
    g_ref.runToEnd();
    const kernels::KernelSet* sets[4];
    const size_t n = kernels::availableKernels(sets, 4);
    for (size_t i = 1; i < n; ++i) {
        CHECK(g_opt.init(g_model, common::ByteSpan(g_arenaOpt, kArenaBytes), *sets[i], e) ==
              common::Status::kOk);
        fill(g_opt, 42);
        g_opt.runToEnd();
        for (uint16_t t : {g_model.boxTensor, g_model.scoreTensor}) {
            const size_t bytes = g_model.tensors[t].shape.elements();
            CHECK_TEXT(std::memcmp(g_ref.tensorData(t), g_opt.tensorData(t), bytes) == 0,
                       sets[i]->name);
        }
    }
}

TEST(DefaultModel, ReferenceOutputsArePinnedSoEveryTargetGivesTheSameBits) {
    // GIVEN the fixed input THEN the reference outputs hash to the recorded value; this suite
    // also runs under qemu for armhf and aarch64, so x86 and ARM are held to the same bits.
    // (A change of the generator or of the arithmetic must update this value on purpose.)
    ErrorText e;
    CHECK(g_ref.init(g_model, common::ByteSpan(g_arenaRef, kArenaBytes),
                     kernels::referenceKernels(), e) == common::Status::kOk);
    fill(g_ref, 42);
    g_ref.runToEnd();
    const auto bytes = [](uint16_t t) { return g_model.tensors[t].shape.elements(); };
    uint32_t crc = crc32Update(0, reinterpret_cast<const uint8_t*>(g_ref.tensorData(g_model.boxTensor)),
                               bytes(g_model.boxTensor));
    crc = crc32Update(crc, reinterpret_cast<const uint8_t*>(g_ref.tensorData(g_model.scoreTensor)),
                      bytes(g_model.scoreTensor));
    UNSIGNED_LONGS_EQUAL(kGoldenOutputCrc, crc);
    // AND the random network is not degenerate: the box outputs spread over many values
    bool seen[256] = {};
    int distinct = 0;
    const int8_t* box = g_ref.tensorData(g_model.boxTensor);
    for (size_t i = 0; i < bytes(g_model.boxTensor); ++i)
        if (!seen[box[i] + 128]) seen[box[i] + 128] = true, ++distinct;
    CHECK(distinct > 50);
}

TEST(DefaultModel, PackedWeightsCountInTheArenaAndAShortArenaIsRefused) {
    ErrorText e;
    CHECK(g_ref.init(g_model, common::ByteSpan(g_arenaRef, kArenaBytes),
                     kernels::referenceKernels(), e) == common::Status::kOk);
    const uint32_t activations = g_ref.arenaBytesNeeded();
    LONGS_EQUAL(0, g_ref.packedWeightBytes());
    const kernels::KernelSet* sets[4];
    const size_t n = kernels::availableKernels(sets, 4);
    for (size_t i = 1; i < n; ++i) {
        CHECK(g_opt.init(g_model, common::ByteSpan(g_arenaOpt, kArenaBytes), *sets[i], e) ==
              common::Status::kOk);
        const uint32_t needed = g_opt.arenaBytesNeeded();
        CHECK(needed >= activations + g_opt.packedWeightBytes());
        // WHEN the arena lacks one byte of the packed weights THEN init refuses it
        CHECK(g_opt.init(g_model, common::ByteSpan(g_arenaOpt, needed - 1), *sets[i], e) ==
              common::Status::kFull);
        CHECK(std::strstr(e.text(), "arena too small") != nullptr);
    }
}
