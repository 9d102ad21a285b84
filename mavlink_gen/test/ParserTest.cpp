// SPDX-License-Identifier: MIT
#include <cstring>
#include <vector>

#include "CppUTest/TestHarness.h"
#include "FrameCollector.hpp"
#include "mavlink/Messages.hpp"
#include "mavlink_gen/Crc.hpp"
#include "mavlink_gen/Encoder.hpp"

using namespace mavlink_gen;
using mavlink_gen::test::FrameCollector;

namespace {

std::vector<uint8_t> heartbeatFrame(uint8_t seq, uint8_t sysid = 1, uint8_t compid = 1) {
    Heartbeat hb;
    hb.type = 2;
    hb.autopilot = 12;
    hb.custom_mode = 0x00030000u + seq;
    uint8_t buf[kMaxFrameLen];
    const size_t n = encodeMessage(common::ByteSpan(buf, sizeof(buf)), FrameHeader{seq, sysid, compid}, hb);
    return std::vector<uint8_t>(buf, buf + n);
}

// A v2 frame with any header and payload, CRC computed with crc_extra (for malformed-frame tests).
std::vector<uint8_t> rawV2(uint32_t msgid, uint8_t incompat, const std::vector<uint8_t>& payload, uint8_t crc_extra) {
    std::vector<uint8_t> f = {kStxV2, static_cast<uint8_t>(payload.size()), incompat, 0, 0, 1, 1,
                              static_cast<uint8_t>(msgid), static_cast<uint8_t>(msgid >> 8),
                              static_cast<uint8_t>(msgid >> 16)};
    f.insert(f.end(), payload.begin(), payload.end());
    uint16_t crc = crcAccumulate(f.data() + 1, f.size() - 1, kCrcInit);
    crc = crcAccumulate(crc_extra, crc);
    f.push_back(static_cast<uint8_t>(crc));
    f.push_back(static_cast<uint8_t>(crc >> 8));
    return f;
}

void feed(Parser& p, const std::vector<uint8_t>& bytes, FrameSink& sink) {
    p.push(common::ConstByteSpan(bytes.data(), bytes.size()), sink);
}

}  // namespace

TEST_GROUP(Parser) {
    Parser parser;
    FrameCollector sink;
};

TEST(Parser, AcceptsV1Frames) {
    // GIVEN a v1 HEARTBEAT (untrimmed, 6-byte header)
    Heartbeat hb;
    hb.type = 6;
    hb.custom_mode = 0xA1B2C3D4u;
    uint8_t payload[Heartbeat::kLen];
    pack(hb, payload);
    uint8_t buf[kMaxFrameLen];
    const size_t n = encodeFrameV1(common::ByteSpan(buf, sizeof(buf)), FrameHeader{9, 255, 190}, 0,
                                   Heartbeat::kCrcExtra, payload, sizeof(payload));
    LONGS_EQUAL(6 + 9 + 2, n);
    // WHEN parsed
    parser.push(common::ConstByteSpan(buf, n), sink);
    // THEN it is delivered as version 1 with its fields
    LONGS_EQUAL(1, sink.frames.size());
    const FrameView f = sink.view(0);
    LONGS_EQUAL(1, f.version);
    LONGS_EQUAL(9, f.seq);
    LONGS_EQUAL(255, f.sysid);
    LONGS_EQUAL(190, f.compid);
    Heartbeat out;
    unpack(f.payload.data(), f.payload.size(), out);
    LONGS_EQUAL(0xA1B2C3D4u, out.custom_mode);
    LONGS_EQUAL(6, out.type);
    LONGS_EQUAL(1, parser.stats().frames_v1);
}

TEST(Parser, RecoversEveryFrameFromGarbage) {
    // GIVEN 200 valid frames with pseudo-random garbage (rich in STX bytes) between them
    std::vector<uint8_t> stream;
    uint32_t lcg = 12345;
    auto next = [&] {
        lcg = lcg * 1103515245u + 12345u;
        return static_cast<uint8_t>(lcg >> 16);
    };
    for (int i = 0; i < 200; ++i) {
        const int junk = next() % 40;
        for (int j = 0; j < junk; ++j) {
            const uint8_t r = next();
            stream.push_back(r < 40 ? kStxV2 : (r < 80 ? kStxV1 : r));
        }
        const std::vector<uint8_t> f = heartbeatFrame(static_cast<uint8_t>(i));
        stream.insert(stream.end(), f.begin(), f.end());
    }
    // WHEN fed byte by byte, then flushed (the tail may sit inside a garbage candidate)
    feed(parser, stream, sink);
    parser.flush(sink);
    // THEN all 200 HEARTBEATs come out, in order
    std::vector<uint8_t> seqs;
    for (size_t i = 0; i < sink.frames.size(); ++i) {
        if (sink.frames[i].view.crc_checked && sink.frames[i].view.msgid == Heartbeat::kMsgId) {
            seqs.push_back(sink.frames[i].view.seq);
        }
    }
    LONGS_EQUAL(200, seqs.size());
    for (size_t i = 0; i < seqs.size(); ++i) LONGS_EQUAL(i, seqs[i]);
    LONGS_EQUAL(200, parser.stats().frames_ok);
}

TEST(Parser, FakeStxWithLongLengthDoesNotSwallowFrames) {
    // GIVEN a v1 STX claiming 255 bytes, followed directly by three real frames
    std::vector<uint8_t> stream = {kStxV1, 255, 0, 0, 0, 0};
    for (uint8_t s = 0; s < 3; ++s) {
        const std::vector<uint8_t> f = heartbeatFrame(s);
        stream.insert(stream.end(), f.begin(), f.end());
    }
    stream.resize(stream.size() + 300, 0x55);
    feed(parser, stream, sink);
    // THEN the three frames are recovered once the fake frame fails
    size_t good = 0;
    for (const auto& c : sink.frames) good += c.view.crc_checked ? 1u : 0u;
    LONGS_EQUAL(3, good);
}

TEST(Parser, FlushRecoversAFrameHiddenAtTheEnd) {
    // GIVEN a garbage v1 STX claiming 200 bytes, then one real frame, then end of input
    std::vector<uint8_t> stream = {kStxV1, 200, 0, 0, 0, 99};
    const std::vector<uint8_t> f = heartbeatFrame(4);
    stream.insert(stream.end(), f.begin(), f.end());
    feed(parser, stream, sink);
    LONGS_EQUAL(0, sink.frames.size());
    // WHEN flushed  THEN the real frame comes out
    parser.flush(sink);
    LONGS_EQUAL(1, sink.frames.size());
    LONGS_EQUAL(4, sink.frames[0].view.seq);
}

TEST(Parser, BadCrcIsCountedAndDropped) {
    // GIVEN a frame with one payload bit flipped, then a good frame
    std::vector<uint8_t> bad = heartbeatFrame(0);
    bad[12] ^= 0x01;
    feed(parser, bad, sink);
    feed(parser, heartbeatFrame(1), sink);
    // THEN only the good one is delivered and one CRC error is counted
    LONGS_EQUAL(1, sink.frames.size());
    LONGS_EQUAL(1, sink.frames[0].view.seq);
    LONGS_EQUAL(1, parser.stats().crc_errors);
}

TEST(Parser, OverlongPayloadIsABadLength) {
    // GIVEN a HEARTBEAT claiming 10 payload bytes (its full length is 9), CRC otherwise right
    const std::vector<uint8_t> f = rawV2(0, 0, std::vector<uint8_t>(10, 1), Heartbeat::kCrcExtra);
    feed(parser, f, sink);
    // THEN it is dropped and counted as a bad length
    LONGS_EQUAL(0, sink.frames.size());
    LONGS_EQUAL(1, parser.stats().bad_lengths);
}

TEST(Parser, ShortV1PayloadIsABadLength) {
    // GIVEN a v1 HEARTBEAT with 5 of its 9 bytes (v1 never trims)
    uint8_t payload[5] = {1, 2, 3, 4, 5};
    uint8_t buf[kMaxFrameLen];
    const size_t n = encodeFrameV1(common::ByteSpan(buf, sizeof(buf)), FrameHeader{}, 0, Heartbeat::kCrcExtra,
                                   payload, sizeof(payload));
    parser.push(common::ConstByteSpan(buf, n), sink);
    LONGS_EQUAL(0, sink.frames.size());
    LONGS_EQUAL(1, parser.stats().bad_lengths);
}

TEST(Parser, UnknownIncompatFlagIsRejected) {
    // GIVEN a HEARTBEAT with incompat bit 0x02 set (undefined)
    const std::vector<uint8_t> f = rawV2(0, 0x02, std::vector<uint8_t>(9, 1), Heartbeat::kCrcExtra);
    feed(parser, f, sink);
    LONGS_EQUAL(0, sink.frames.size());
    LONGS_EQUAL(1, parser.stats().bad_incompat);
}

TEST(Parser, UnknownMsgidIsReportedUnverified) {
    // GIVEN a frame of a message not in our dialect (id 9999)
    const std::vector<uint8_t> f = rawV2(9999, 0, {1, 2, 3}, 0);
    feed(parser, f, sink);
    // THEN it is delivered for routing, marked CRC-unverifiable, and counted
    LONGS_EQUAL(1, sink.frames.size());
    const FrameView v = sink.view(0);
    LONGS_EQUAL(9999, v.msgid);
    CHECK_FALSE(v.crc_checked);
    POINTERS_EQUAL(nullptr, v.info);
    LONGS_EQUAL(3, v.payload.size());
    LONGS_EQUAL(f.size(), v.raw.size());
    LONGS_EQUAL(1, parser.stats().frames_unknown);
    LONGS_EQUAL(0, parser.stats().frames_ok);
}

TEST(Parser, SequenceGapsAreCountedPerStream) {
    // GIVEN stream 1/1 sending 0, 1, 5 (three lost) and stream 2/1 sending 0, 1 (none lost)
    feed(parser, heartbeatFrame(0, 1, 1), sink);
    feed(parser, heartbeatFrame(0, 2, 1), sink);
    feed(parser, heartbeatFrame(1, 1, 1), sink);
    feed(parser, heartbeatFrame(1, 2, 1), sink);
    feed(parser, heartbeatFrame(5, 1, 1), sink);
    // THEN one gap of three frames on 1/1, nothing on 2/1
    const StreamStats* a = parser.findStream(1, 1);
    const StreamStats* b = parser.findStream(2, 1);
    CHECK(a != nullptr);
    CHECK(b != nullptr);
    LONGS_EQUAL(1, a->seq_gaps);
    LONGS_EQUAL(3, a->frames_lost);
    LONGS_EQUAL(3, a->frames_ok);
    LONGS_EQUAL(0, b->seq_gaps);
    LONGS_EQUAL(1, parser.stats().seq_gaps);
}

TEST(Parser, SequenceWrapIsNotAGap) {
    feed(parser, heartbeatFrame(255), sink);
    feed(parser, heartbeatFrame(0), sink);
    LONGS_EQUAL(0, parser.stats().seq_gaps);
}

TEST(Parser, CrcErrorIsChargedToAKnownStream) {
    feed(parser, heartbeatFrame(0, 3, 1), sink);
    std::vector<uint8_t> bad = heartbeatFrame(1, 3, 1);
    bad[bad.size() - 1] ^= 0xFF;
    feed(parser, bad, sink);
    LONGS_EQUAL(1, parser.findStream(3, 1)->crc_errors);
}

TEST(Parser, StreamTableOverflowIsCounted) {
    // GIVEN one more (sysid, compid) than the table holds
    for (size_t i = 0; i <= Parser::kMaxStreams; ++i) feed(parser, heartbeatFrame(0, static_cast<uint8_t>(i + 1)), sink);
    // THEN every frame is still delivered, and the overflow is counted
    LONGS_EQUAL(Parser::kMaxStreams + 1, sink.frames.size());
    LONGS_EQUAL(Parser::kMaxStreams, parser.streamCount());
    LONGS_EQUAL(1, parser.stats().stream_overflow);
}

TEST(Parser, UnknownCompatFlagsAreIgnored) {
    // GIVEN a HEARTBEAT with a compat flag set (none defined; receivers ignore them)
    std::vector<uint8_t> f = rawV2(0, 0, std::vector<uint8_t>(9, 1), Heartbeat::kCrcExtra);
    f[3] = 0x80;
    uint16_t crc = crcAccumulate(f.data() + 1, f.size() - 3, kCrcInit);
    crc = crcAccumulate(Heartbeat::kCrcExtra, crc);
    f[f.size() - 2] = static_cast<uint8_t>(crc);
    f[f.size() - 1] = static_cast<uint8_t>(crc >> 8);
    feed(parser, f, sink);
    LONGS_EQUAL(1, sink.frames.size());
    LONGS_EQUAL(0x80, sink.frames[0].view.compat_flags);
}

TEST_GROUP(Framer){};

TEST(Framer, NumbersFramesAndWrapsTheSequence) {
    // GIVEN a framer for 1/191  WHEN 257 frames are written  THEN seq runs 0..255, 0
    Framer framer(1, 191);
    Parser parser;
    FrameCollector sink;
    uint8_t buf[kMaxFrameLen];
    for (int i = 0; i < 257; ++i) {
        const size_t n = framer.write(common::ByteSpan(buf, sizeof(buf)), Heartbeat{});
        parser.push(common::ConstByteSpan(buf, n), sink);
    }
    LONGS_EQUAL(257, sink.frames.size());
    LONGS_EQUAL(255, sink.frames[255].view.seq);
    LONGS_EQUAL(0, sink.frames[256].view.seq);
    LONGS_EQUAL(191, sink.frames[0].view.compid);
    LONGS_EQUAL(0, parser.stats().seq_gaps);
}

TEST(Framer, TooSmallBufferWritesNothingAndKeepsTheSequence) {
    // GIVEN an ATTITUDE whose last field is set (28 payload bytes, a 40-byte frame) and 20 bytes
    Framer framer(1, 1);
    Attitude att;
    att.yawspeed = 1.0f;
    uint8_t buf[20];
    LONGS_EQUAL(0, framer.write(common::ByteSpan(buf, sizeof(buf)), att));
    LONGS_EQUAL(0, framer.nextSeq());
    uint8_t v1[4];
    LONGS_EQUAL(0, encodeFrameV1(common::ByteSpan(v1, sizeof(v1)), FrameHeader{}, 0, 50, v1, 0));
    LONGS_EQUAL(0, encodeFrameV2(common::ByteSpan(buf, sizeof(buf)), FrameHeader{}, 0x1000000u, 0, buf, 1, nullptr));
}
