// SPDX-License-Identifier: MIT
#include "vision/ArenaPlanner.hpp"

#include <cstdio>
#include <cstring>
#include <vector>

#include "CppUTest/TestHarness.h"
#include "vision/Engine.hpp"
#include "vision/ModelLoader.hpp"
#include "vision/kernels/Reference.hpp"
#include "vision/test/BlobBuilder.hpp"

using vision::BufferLifetime;
using vision::planArena;

namespace {
void checkNoSharedBytes(const BufferLifetime* b, size_t n, const uint32_t* off, uint32_t needed) {
    for (size_t i = 0; i < n; ++i) {
        if (b[i].firstUse < 0) continue;
        CHECK(off[i] % vision::kArenaAlignment == 0);
        CHECK(off[i] + b[i].bytes <= needed);
        for (size_t j = i + 1; j < n; ++j) {
            if (b[j].firstUse < 0 || !vision::lifetimesOverlap(b[i], b[j])) continue;
            const bool apart = off[i] + b[i].bytes <= off[j] || off[j] + b[j].bytes <= off[i];
            CHECK_TEXT(apart, "buffers live at the same time share bytes");
        }
    }
}
}  // namespace

TEST_GROUP(ArenaPlanner){};

TEST(ArenaPlanner, ChainReusesDeadBuffers) {
    // GIVEN a -> b -> c where a dies before c is born
    const BufferLifetime b[3] = {{1000, 0, 1}, {1000, 1, 2}, {1000, 2, 3}};
    uint32_t off[3];
    // WHEN planned THEN only two buffers' worth is needed and a and c share
    const uint32_t needed = planArena(b, 3, off);
    LONGS_EQUAL(2016, needed);
    LONGS_EQUAL(off[0], off[2]);
    checkNoSharedBytes(b, 3, off, needed);
}

TEST(ArenaPlanner, UnusedBuffersTakeNoSpace) {
    const BufferLifetime b[2] = {{64, 0, 0}, {5000, -1, -1}};
    uint32_t off[2];
    LONGS_EQUAL(64, planArena(b, 2, off));
}

TEST(ArenaPlanner, RandomLifetimesNeverOverlapInSpace) {
    uint32_t state = 7;
    for (int round = 0; round < 50; ++round) {
        BufferLifetime b[60];
        uint32_t off[60];
        uint64_t peakLive = 0;
        for (auto& x : b) {
            state = state * 1103515245u + 12345u;
            x.bytes = 1 + (state >> 8) % 5000;
            x.firstUse = static_cast<int32_t>((state >> 4) % 40);
            x.lastUse = x.firstUse + static_cast<int32_t>((state >> 20) % 8);
        }
        const uint32_t needed = planArena(b, 60, off);
        checkNoSharedBytes(b, 60, off, needed);
        for (int32_t t = 0; t < 48; ++t) {
            uint64_t live = 0;
            for (auto& x : b) live += (x.firstUse <= t && t <= x.lastUse) ? x.bytes : 0;
            if (live > peakLive) peakLive = live;
        }
        CHECK(needed >= peakLive);
    }
}

TEST(ArenaPlanner, EngineRefusesASmallArenaNamingTheNumbers) {
    // GIVEN a model and an arena one byte short of its plan
    static vision::Model model;
    const std::vector<uint8_t> blob = vision::test::BlobBuilder::smallSsd().build();
    vision::ErrorText e;
    CHECK(vision::loadModel(common::ConstByteSpan(blob.data(), blob.size()), model, e) ==
          common::Status::kOk);
    alignas(16) static uint8_t arena[64 * 1024];
    static vision::Engine engine;
    CHECK(engine.init(model, common::ByteSpan(arena, sizeof arena),
                      vision::kernels::referenceKernels(), e) == common::Status::kOk);
    const uint32_t needed = engine.arenaBytesNeeded();
    // WHEN initialised with needed - 1 bytes THEN refused, and the message names both sizes
    CHECK(engine.init(model, common::ByteSpan(arena, needed - 1),
                      vision::kernels::referenceKernels(), e) == common::Status::kFull);
    char expect[120];
    std::snprintf(expect, sizeof expect, "needs %u bytes, arena has %u", needed, needed - 1);
    STRCMP_CONTAINS(expect, e.text());
}
