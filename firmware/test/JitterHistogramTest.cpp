// SPDX-License-Identifier: MIT
#include "firmware/JitterHistogram.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(JitterHistogram){};

TEST(JitterHistogram, PercentilesFromKnownDistribution) {
    // GIVEN 98 samples of 5 us, one of 200 us and one of 10 s (overflow)
    fw::JitterHistogram h;
    for (int i = 0; i < 98; ++i) h.record(5);
    h.record(200);
    h.record(10000000);
    // THEN p50 lies in the first bin, p99 in the 200 us bin and p100 is the exact maximum
    LONGS_EQUAL(fw::JitterHistogram::kBinUs - 1, h.percentileUs(50));
    LONGS_EQUAL(200 + fw::JitterHistogram::kBinUs - 1 - (200 % fw::JitterHistogram::kBinUs),
                h.percentileUs(99));
    LONGS_EQUAL(10000000, h.percentileUs(100));
    LONGS_EQUAL(10000000, h.maxUs());
    LONGS_EQUAL(100, h.total());
}

TEST(JitterHistogram, EmptyReportsZero) {
    fw::JitterHistogram h;
    LONGS_EQUAL(0, h.percentileUs(99));
    LONGS_EQUAL(0, h.maxUs());
}

TEST(JitterHistogram, PercentileNeverExceedsMax) {
    fw::JitterHistogram h;
    h.record(3);
    LONGS_EQUAL(3, h.percentileUs(50));
}
