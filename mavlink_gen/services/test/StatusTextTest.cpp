// SPDX-License-Identifier: MIT
// STATUSTEXT texts, severities and chunking of long texts.
#include <cstring>
#include <string>

#include "mavlink_gen/services/StatusText.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using mavlink_gen::services::Severity;
using mavlink_gen::services::StatusTextQueue;
using mavlink_gen::services::TextBuilder;

namespace {
std::string textOf(const mavlink_gen::Statustext& s) { return std::string(s.text, strnlen(s.text, 50)); }
}  // namespace

TEST_GROUP(StatusText) {
    StatusTextQueue q;
};

TEST(StatusText, ShortTextIsOneUnchunkedMessage) {
    CHECK(q.post(Severity::kWarning, "hello") == common::Status::kOk);
    mavlink_gen::Statustext s;
    CHECK_TRUE(q.pop(s));
    LONGS_EQUAL(4, s.severity);
    LONGS_EQUAL(0, s.id);
    STRCMP_EQUAL("hello", textOf(s).c_str());
    CHECK_FALSE(q.pop(s));
}

TEST(StatusText, FiftyCharactersFitOneMessageWithoutTerminator) {
    const std::string t(50, 'x');
    CHECK(q.post(Severity::kInfo, t.c_str()) == common::Status::kOk);
    LONGS_EQUAL(1, q.pending());
    mavlink_gen::Statustext s;
    CHECK_TRUE(q.pop(s));
    LONGS_EQUAL(0, s.id);
    STRCMP_EQUAL(t.c_str(), textOf(s).c_str());
}

TEST(StatusText, LongTextIsChunkedWithOneIdAndCountingSeq) {
    std::string t;
    for (int i = 0; i < 120; ++i) t += static_cast<char>('a' + i % 26);
    CHECK(q.post(Severity::kError, t.c_str()) == common::Status::kOk);
    LONGS_EQUAL(3, q.pending());
    std::string joined;
    mavlink_gen::Statustext s;
    for (uint8_t c = 0; c < 3; ++c) {
        CHECK_TRUE(q.pop(s));
        CHECK(s.id != 0);
        LONGS_EQUAL(c, s.chunk_seq);
        LONGS_EQUAL(3, s.severity);
        joined += textOf(s);
    }
    STRCMP_EQUAL(t.c_str(), joined.c_str());
}

TEST(StatusText, AMultipleOfFiftyGetsAnEmptyClosingChunk) {
    const std::string t(100, 'y');
    CHECK(q.post(Severity::kInfo, t.c_str()) == common::Status::kOk);
    LONGS_EQUAL(3, q.pending());
    mavlink_gen::Statustext s;
    CHECK_TRUE(q.pop(s));
    CHECK_TRUE(q.pop(s));
    CHECK_TRUE(q.pop(s));
    LONGS_EQUAL(2, s.chunk_seq);
    LONGS_EQUAL(0, s.text[0]);
}

TEST(StatusText, ConsecutiveChunkedTextsHaveDifferentIds) {
    const std::string t(60, 'z');
    CHECK(q.post(Severity::kInfo, t.c_str()) == common::Status::kOk);
    CHECK(q.post(Severity::kInfo, t.c_str()) == common::Status::kOk);
    mavlink_gen::Statustext a, b;
    CHECK_TRUE(q.pop(a));
    CHECK_TRUE(q.pop(b));
    CHECK_TRUE(q.pop(b));
    CHECK(a.id != b.id);
}

TEST(StatusText, FullQueueDropsTheWholeTextAndCountsIt) {
    for (size_t i = 0; i < StatusTextQueue::kCapacity - 1; ++i) CHECK(q.post(Severity::kInfo, "x") == common::Status::kOk);
    const std::string t(60, 'z');
    CHECK(q.post(Severity::kInfo, t.c_str()) == common::Status::kFull);
    LONGS_EQUAL(StatusTextQueue::kCapacity - 1, q.pending());
    LONGS_EQUAL(1, q.dropped());
}

TEST(StatusText, OverlongTextIsCutAndCounted) {
    const std::string t(300, 'w');
    CHECK(q.post(Severity::kInfo, t.c_str()) == common::Status::kOk);
    LONGS_EQUAL(1, q.truncated());
    LONGS_EQUAL(5, q.pending());  // 200 characters: four full chunks and the closing one
}

TEST(StatusText, NumbersFormatWithoutPrintf) {
    TextBuilder t;
    t.addNumber(1.5).add(' ').addNumber(-0.25).add(' ').addNumber(3.0).add(' ').addNumber(0.9996).add(' ');
    t.addInt(-9223372036854775807LL - 1).add(' ').addNumber(12.34567, 2);
    STRCMP_EQUAL("1.5 -0.25 3 1 -9223372036854775808 12.35", t.c_str());
}

TEST(StatusText, EventsCarryTheirSeverities) {
    mavlink_gen::services::events::modeChanged(q, "MISSION", "AVOID");
    mavlink_gen::services::events::targetAcquired(q, 3, 42.25f);
    mavlink_gen::services::events::targetLost(q, 3);
    mavlink_gen::services::events::fault(q, "camera timeout");
    mavlink_gen::Statustext s;
    CHECK_TRUE(q.pop(s));
    STRCMP_EQUAL("kestrel: mode MISSION -> AVOID", textOf(s).c_str());
    LONGS_EQUAL(6, s.severity);
    CHECK_TRUE(q.pop(s));
    STRCMP_EQUAL("kestrel: target 3 acquired at 42.3 m", textOf(s).c_str());
    LONGS_EQUAL(5, s.severity);
    CHECK_TRUE(q.pop(s));
    STRCMP_EQUAL("kestrel: target 3 lost", textOf(s).c_str());
    CHECK_TRUE(q.pop(s));
    STRCMP_EQUAL("kestrel fault: camera timeout", textOf(s).c_str());
    LONGS_EQUAL(2, s.severity);
}
