// SPDX-License-Identifier: MIT
#include "common/Pool.hpp"

#include "CppUTest/TestHarness.h"

using common::Pool;

TEST_GROUP(Pool){};

TEST(Pool, ExhaustionReturnsNullAndCounts) {
    Pool<int, 2> p;
    int* a = p.acquire();
    int* b = p.acquire();
    CHECK(a != nullptr);
    CHECK(b != nullptr);
    CHECK(a != b);
    POINTERS_EQUAL(nullptr, p.acquire());
    LONGS_EQUAL(1, p.exhausted());
    LONGS_EQUAL(2, p.highWater());
}

TEST(Pool, ReleaseRefusesForeignAndDoubleRelease) {
    Pool<int, 2> p;
    int foreign = 0;
    int* a = p.acquire();
    CHECK_FALSE(p.release(&foreign));
    CHECK_TRUE(p.release(a));
    CHECK_FALSE(p.release(a));
    LONGS_EQUAL(0, p.inUse());
    CHECK(p.acquire() == a);
}
