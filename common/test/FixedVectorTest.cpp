// SPDX-License-Identifier: MIT
#include "common/FixedVector.hpp"

#include "CppUTest/TestHarness.h"

using common::FixedVector;
using common::IFixedVector;
using common::Status;

namespace {
int sumThroughInterface(const IFixedVector<int>& v) {
    int s = 0;
    for (int x : v) s += x;
    return s;
}
}  // namespace

TEST_GROUP(FixedVector){};

TEST(FixedVector, PushUntilFullThenRefusesAndCounts) {
    // GIVEN a vector of capacity 3
    FixedVector<int, 3> v;
    // WHEN four items are pushed
    CHECK(v.push(1) == Status::kOk);
    CHECK(v.push(2) == Status::kOk);
    CHECK(v.push(3) == Status::kOk);
    // THEN the fourth is refused, counted, and the stored items are untouched
    CHECK(v.push(4) == Status::kFull);
    LONGS_EQUAL(3, v.size());
    LONGS_EQUAL(1, v.rejected());
    LONGS_EQUAL(6, sumThroughInterface(v));
}

TEST(FixedVector, HighWaterSurvivesClear) {
    FixedVector<int, 4> v;
    CHECK(v.push(1) == Status::kOk);
    CHECK(v.push(2) == Status::kOk);
    v.clear();
    CHECK(v.empty());
    LONGS_EQUAL(2, v.highWater());
}

TEST(FixedVector, SwapEraseMovesLastIntoHole) {
    FixedVector<int, 4> v;
    for (int i = 0; i < 4; ++i) CHECK(v.push(i * 10) == Status::kOk);
    CHECK(v.swapErase(1) == Status::kOk);
    LONGS_EQUAL(3, v.size());
    LONGS_EQUAL(30, v[1]);
    CHECK(v.swapErase(3) == Status::kInvalid);
}

TEST(FixedVector, PopBackOnEmptyIsReported) {
    FixedVector<int, 2> v;
    int out = -1;
    CHECK(v.popBack(out) == Status::kEmpty);
    LONGS_EQUAL(-1, out);
    CHECK(v.push(7) == Status::kOk);
    CHECK(v.popBack(out) == Status::kOk);
    LONGS_EQUAL(7, out);
}
