// SPDX-License-Identifier: MIT
#include <cstring>

#include "firmware/detect/DetectionDatagram.hpp"
#include "firmware/detect/Detections.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

namespace {
fw::DatagramError parse(const char* text, fw::DetectionFrame& f) {
    return fw::parseDetectionDatagram(reinterpret_cast<const uint8_t*>(text), std::strlen(text), f);
}
}  // namespace

TEST_GROUP(DetectionDatagram){};

TEST(DetectionDatagram, ParsesBoxesIntoFrameFractions) {
    fw::DetectionFrame f;
    CHECK(parse("KDET1 42 640 480 2\n1 0.91 320 240 352 264\n0 0.5 0 0 64 48\n", f) == fw::DatagramError::kNone);
    LONGS_EQUAL(42, f.sequence);
    LONGS_EQUAL(2, f.count);
    LONGS_EQUAL(1, f.boxes[0].class_id);
    DOUBLES_EQUAL(0.91, f.boxes[0].confidence, 1e-6);
    DOUBLES_EQUAL(0.5, f.boxes[0].x_min, 1e-6);
    DOUBLES_EQUAL(0.55, f.boxes[0].y_max, 1e-6);
    DOUBLES_EQUAL(0.1, f.boxes[1].x_max, 1e-6);
}

TEST(DetectionDatagram, EmptyFrameIsValid) {
    fw::DetectionFrame f;
    f.count = 5;
    CHECK(parse("KDET1 7 640 480 0\n", f) == fw::DatagramError::kNone);
    LONGS_EQUAL(0, f.count);
}

TEST(DetectionDatagram, MalformedInputIsRefusedWhole) {
    fw::DetectionFrame f;
    f.sequence = 99;
    CHECK(parse("HELLO", f) == fw::DatagramError::kBadHeader);
    CHECK(parse("KDET1 1 640 480\n", f) == fw::DatagramError::kBadHeader);
    CHECK(parse("KDET1 1 0 480 0\n", f) == fw::DatagramError::kBadImageSize);
    CHECK(parse("KDET1 1 640 480 9\n", f) == fw::DatagramError::kTooManyBoxes);
    CHECK(parse("KDET1 1 640 480 1\n1 1.5 0 0 10 10\n", f) == fw::DatagramError::kBadBox);   // score > 1
    CHECK(parse("KDET1 1 640 480 1\n1 0.5 10 0 5 10\n", f) == fw::DatagramError::kBadBox);   // x1 < x0
    CHECK(parse("KDET1 1 640 480 2\n1 0.5 0 0 10 10\n", f) == fw::DatagramError::kBadBox);   // a box short
    CHECK(parse("KDET1 1 640 480 1\n1 0.5 0 0 10 10\nextra", f) == fw::DatagramError::kTrailingData);
    CHECK(parse("KDET1 1 640 480 1\n1 nan 0 0 10 10\n", f) == fw::DatagramError::kBadBox);
    LONGS_EQUAL(99, f.sequence);  // nothing was half-written
    const uint8_t nul[] = {'K', 'D', 'E', 'T', '1', ' ', 0, '1'};
    CHECK(fw::parseDetectionDatagram(nul, sizeof nul, f) == fw::DatagramError::kBadHeader);
    uint8_t big[2000];
    std::memset(big, ' ', sizeof big);
    CHECK(fw::parseDetectionDatagram(big, sizeof big, f) == fw::DatagramError::kTooLong);
}

TEST(DetectionDatagram, FormatThenParseRoundTrips) {
    fw::DetectionFrame f;
    f.sequence = 5;
    f.count = 1;
    f.boxes[0] = {2, 0.75f, 0.25f, 0.5f, 0.375f, 0.625f};
    char text[256];
    const size_t n = fw::formatDetectionDatagram(f, 640, 480, text, sizeof text);
    CHECK(n > 0);
    fw::DetectionFrame g;
    CHECK(fw::parseDetectionDatagram(reinterpret_cast<const uint8_t*>(text), n, g) == fw::DatagramError::kNone);
    LONGS_EQUAL(2, g.boxes[0].class_id);
    DOUBLES_EQUAL(0.25, g.boxes[0].x_min, 1e-4);
    DOUBLES_EQUAL(0.625, g.boxes[0].y_max, 1e-4);
}

TEST_GROUP(DetectionBuffer){};

TEST(DetectionBuffer, EveryFrameIsTakenInOrderAndOnlyAnOverflowDropsTheOldest) {
    // GIVEN a detector that published three frames between two guidance ticks
    fw::DetectionBuffer buf;
    fw::DetectionFrame f;
    for (uint32_t s = 1; s <= 3; ++s) {
        f.sequence = s;
        buf.publish(f);
    }
    // WHEN guidance takes them THEN it gets all three, oldest first, then nothing
    fw::DetectionFrame got;
    for (uint32_t s = 1; s <= 3; ++s) {
        CHECK(buf.take(got));
        LONGS_EQUAL(s, got.sequence);
    }
    CHECK_FALSE(buf.take(got));
    LONGS_EQUAL(0, buf.overwritten());
    LONGS_EQUAL(3, buf.highWater());
    // AND when guidance falls more than kDepth frames behind, the oldest go, counted
    for (uint32_t s = 10; s < 10 + fw::DetectionBuffer::kDepth + 2; ++s) {
        f.sequence = s;
        buf.publish(f);
    }
    LONGS_EQUAL(2, buf.overwritten());
    CHECK(buf.take(got));
    LONGS_EQUAL(12, got.sequence);
    LONGS_EQUAL(3 + fw::DetectionBuffer::kDepth + 2, buf.published());
}
