// SPDX-License-Identifier: MIT
#include "vision/Engine.hpp"

#include <cstring>
#include <vector>

#include "CppUTest/TestHarness.h"
#include "vision/ModelLoader.hpp"
#include "vision/kernels/Reference.hpp"
#include "vision/test/BlobBuilder.hpp"

using common::Status;
using vision::Engine;
using vision::StepResult;
using vision::TimeSource;

namespace {
vision::Model g_model;
alignas(16) uint8_t g_arena[64 * 1024];

// Each reading of the clock advances it by a fixed step.
struct TickingClock {
    uint64_t now_us = 1000;
    uint64_t step_us = 10;
};
uint64_t tickingNow(void* c) {
    auto* clock = static_cast<TickingClock*>(c);
    clock->now_us += clock->step_us;
    return clock->now_us;
}
// Time is the work done: 1 MAC = 1 ns, so a tile's duration is its MACs / 1000 µs.
uint64_t workNow(void* e) { return static_cast<Engine*>(e)->macsDone() / 1000u; }

void fillInput(Engine& e, uint32_t seed) {
    for (int8_t& q : e.input()) {
        seed = seed * 1664525u + 1013904223u;
        q = static_cast<int8_t>(static_cast<int32_t>(seed >> 24) - 128);
    }
}

std::vector<int8_t> outputs(const Engine& e) {
    const vision::Model& m = e.model();
    const size_t nb = m.tensors[m.boxTensor].shape.elements();
    const size_t ns = m.tensors[m.scoreTensor].shape.elements();
    std::vector<int8_t> v(e.tensorData(m.boxTensor), e.tensorData(m.boxTensor) + nb);
    v.insert(v.end(), e.tensorData(m.scoreTensor), e.tensorData(m.scoreTensor) + ns);
    return v;
}
}  // namespace

TEST_GROUP(Engine) {
    std::vector<uint8_t> blob;
    Engine engine;
    vision::ErrorText error;
    void setup() override {
        blob = vision::test::BlobBuilder::smallSsd().build();
        CHECK(vision::loadModel(common::ConstByteSpan(blob.data(), blob.size()), g_model, error) ==
              Status::kOk);
    }
    void init(uint32_t tileMacs) {
        CHECK(engine.init(g_model, common::ByteSpan(g_arena, sizeof g_arena),
                          vision::kernels::referenceKernels(), error, tileMacs) == Status::kOk);
    }
};

TEST(Engine, WholeRunIsDeterministicAndNotDegenerate) {
    init(Engine::kDefaultTileMacs);
    fillInput(engine, 3);
    engine.runToEnd();
    const std::vector<int8_t> first = outputs(engine);
    engine.runToEnd();
    CHECK(first == outputs(engine));
    // Random weights still spread the outputs: more than a handful of distinct values
    bool seen[256] = {};
    int distinct = 0;
    for (int8_t v : first) distinct += seen[v + 128] ? 0 : (seen[v + 128] = true, 1);
    CHECK(distinct > 10);
}

TEST(Engine, TiledRunGivesTheSameBitsAsOneTilePerLayer) {
    // GIVEN the same input run with one row per tile and with whole layers
    init(1);
    CHECK(engine.tileCount() > g_model.numLayers);
    fillInput(engine, 9);
    engine.runToEnd();
    const std::vector<int8_t> tiled = outputs(engine);
    init(1u << 30);
    LONGS_EQUAL(g_model.numLayers, engine.tileCount());
    fillInput(engine, 9);
    engine.runToEnd();
    CHECK(tiled == outputs(engine));
}

TEST(Engine, StepStopsOnceTheSliceIsSpent) {
    // GIVEN a clock that moves 10 µs per reading and a 25 µs slice
    init(1);
    TickingClock clock;
    const TimeSource time{tickingNow, &clock};
    fillInput(engine, 5);
    engine.begin();
    // WHEN stepped THEN each slice runs 3 tiles (readings at +10, +20, +30 after the start)
    CHECK(engine.step(25, time) == StepResult::kPending);
    LONGS_EQUAL(3, engine.tilesLastStep());
    uint32_t steps = 1;
    while (engine.step(25, time) == StepResult::kPending) ++steps;
    LONGS_EQUAL((engine.tileCount() + 2) / 3, steps + 1);
    CHECK(engine.step(25, time) == StepResult::kIdle);
}

TEST(Engine, SlicedRunMatchesWholeRunAndOverrunsByAtMostOneTile) {
    init(2000);
    fillInput(engine, 11);
    engine.runToEnd();
    const std::vector<int8_t> whole = outputs(engine);
    // GIVEN time that advances with the work done, and a slice of 3 µs (3000 MACs)
    const TimeSource time{workNow, &engine};
    const uint64_t tileUs = engine.largestTileMacs() / 1000u + 1u;
    fillInput(engine, 11);
    engine.begin();
    StepResult r = StepResult::kPending;
    uint32_t slices = 0;
    while (r == StepResult::kPending) {
        const uint64_t before = time.now();
        r = engine.step(3, time);
        // THEN no slice runs past its budget by more than one tile
        CHECK(time.now() - before <= 3 + tileUs);
        ++slices;
    }
    CHECK(r == StepResult::kDone);
    CHECK(slices > 5);
    CHECK(whole == outputs(engine));
}

// Nearest upsampling: output pixel (y, x) is input pixel (y / 2, x / 2), channel for channel,
// for an even output and for one a row and a column short of twice the input (an odd map).
TEST(Engine, UpsampleRepeatsEachPixelTwiceEachWay) {
    for (const uint16_t outRows : {uint16_t{6}, uint16_t{5}}) {
        const uint16_t outCols = static_cast<uint16_t>(outRows + 2);  // 8 or 7, from 4 columns
        blob = vision::test::BlobBuilder::upsampling(3, 4, outRows, outCols).build();
        CHECK(vision::loadModel(common::ConstByteSpan(blob.data(), blob.size()), g_model, error) ==
              Status::kOk);
        for (const uint32_t tileMacs : {1u, 1u << 20}) {  // a row per tile, and the whole map
            init(tileMacs);
            fillInput(engine, 7);
            engine.runToEnd();
            const int8_t* in = engine.tensorData(0);
            // The upsampled map's bytes, as its reshape into the box tensor kept them (the
            // arena may reuse the map's own bytes once the reshape has read them).
            const int8_t* up = engine.tensorData(g_model.boxTensor);
            for (uint32_t y = 0; y < outRows; ++y)
                for (uint32_t x = 0; x < outCols; ++x)
                    for (uint32_t c = 0; c < 4; ++c)
                        CHECK_EQUAL(in[((y / 2) * 4 + x / 2) * 4 + c], up[(y * outCols + x) * 4 + c]);
        }
    }
}
