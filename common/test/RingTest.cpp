// SPDX-License-Identifier: MIT
#include "common/Ring.hpp"

#include "CppUTest/TestHarness.h"

using common::Ring;
using common::Status;

TEST_GROUP(Ring){};

TEST(Ring, FifoOrderAcrossWrap) {
    Ring<int, 3> r;
    int out = 0;
    for (int round = 0; round < 5; ++round) {
        CHECK(r.push(round) == Status::kOk);
        CHECK(r.push(round + 100) == Status::kOk);
        CHECK(r.pop(out) == Status::kOk);
        LONGS_EQUAL(round, out);
        CHECK(r.pop(out) == Status::kOk);
        LONGS_EQUAL(round + 100, out);
    }
    CHECK(r.empty());
}

TEST(Ring, FullRefusesNewItemAndKeepsOld) {
    Ring<int, 2> r;
    CHECK(r.push(1) == Status::kOk);
    CHECK(r.push(2) == Status::kOk);
    CHECK(r.push(3) == Status::kFull);
    LONGS_EQUAL(1, r.rejected());
    LONGS_EQUAL(1, r.peek(0));
    LONGS_EQUAL(2, r.peek(1));
    LONGS_EQUAL(2, r.highWater());
}

TEST(Ring, PopEmptyReportsEmpty) {
    Ring<int, 2> r;
    int out = 42;
    CHECK(r.pop(out) == Status::kEmpty);
    LONGS_EQUAL(42, out);
}
