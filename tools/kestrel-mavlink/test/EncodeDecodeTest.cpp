// SPDX-License-Identifier: MIT
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "CppUTest/TestHarness.h"
#include "mavlink/MessageTable.hpp"
#include "mavlink/Messages.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/test/FieldFill.hpp"
#include "mavlink_gen/test/FrameCollector.hpp"
#include "tools/kestrel-mavlink/MavJson.hpp"
#include "tools/kestrel-mavlink/Streams.hpp"

using namespace mavlink_gen;
using namespace kestrel_mavlink;

namespace {

template <typename M>
std::vector<uint8_t> frameOf(const M& msg, uint8_t seq = 3, Signer* signer = nullptr) {
    uint8_t buf[kMaxFrameLen];
    const size_t n = encodeMessage(common::ByteSpan(buf, sizeof(buf)), FrameHeader{seq, 42, 191}, msg, signer);
    return std::vector<uint8_t>(buf, buf + n);
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    std::string l;
    while (std::getline(in, l)) out.push_back(l);
    return out;
}

std::string decode(const std::vector<uint8_t>& bytes, bool tlog = false) {
    std::ostringstream out, err;
    decodeBytes(bytes, tlog, out, err);
    return out.str();
}

std::vector<uint8_t> encode(const std::string& text, int* rc = nullptr, std::string* errors = nullptr) {
    std::istringstream in(text);
    std::ostringstream out, err;
    const int r = encodeLines(in, out, err);
    if (rc != nullptr) *rc = r;
    if (errors != nullptr) *errors = err.str();
    const std::string s = out.str();
    return std::vector<uint8_t>(s.begin(), s.end());
}

}  // namespace

TEST_GROUP(EncodeDecode){};

TEST(EncodeDecode, EveryMessageRoundTripsThroughJson) {
    size_t messages = 0;
    forEachMessageType([&](auto msg) {
        using M = decltype(msg);
        // GIVEN a frame with every field (arrays too) distinct and non-zero
        test::Filler fill;
        visitFields(msg, fill);
        const std::vector<uint8_t> frame = frameOf(msg);
        // WHEN decoded to JSON and encoded back
        const std::vector<std::string> out = lines(decode(frame));
        LONGS_EQUAL_TEXT(2, out.size(), M::kName);  // the frame and the summary
        CHECK_TEXT(out[0].find(std::string("\"name\":\"") + M::kName + "\"") != std::string::npos, M::kName);
        const std::vector<uint8_t> again = encode(out[0] + "\n");
        // THEN the bytes are identical and every field unpacks to its value
        CHECK_TEXT(again == frame, M::kName);
        Parser parser;
        test::FrameCollector sink;
        parser.push(common::ConstByteSpan(again.data(), again.size()), sink);
        LONGS_EQUAL_TEXT(1, sink.frames.size(), M::kName);
        M back;
        const FrameView v = sink.view(0);
        unpack(v.payload.data(), v.payload.size(), back);
        test::FillChecker check;
        visitFields(back, check);
        LONGS_EQUAL_TEXT(0, check.mismatches, check.first_bad != nullptr ? check.first_bad : M::kName);
        ++messages;
    });
    LONGS_EQUAL(kMessageCount, messages);
}

TEST(EncodeDecode, NonFiniteFloatsTravelAsStrings) {
    CommandLong c;
    c.command = 176;
    c.param1 = std::numeric_limits<float>::quiet_NaN();
    c.param2 = std::numeric_limits<float>::infinity();
    c.param3 = -std::numeric_limits<float>::infinity();
    c.param4 = 0.1f;
    const std::vector<uint8_t> frame = frameOf(c);
    const std::string json = lines(decode(frame))[0];
    CHECK(json.find("\"param1\":\"NaN\"") != std::string::npos);
    CHECK(json.find("\"param2\":\"Infinity\"") != std::string::npos);
    CHECK(json.find("\"param3\":\"-Infinity\"") != std::string::npos);
    CHECK(json.find("\"param4\":0.100000001") != std::string::npos);
    CHECK(encode(json) == frame);
}

TEST(EncodeDecode, SixtyFourBitBeyond2To53IsAString) {
    SystemTime t;
    t.time_unix_usec = (uint64_t{1} << 60) + 1u;
    Timesync ts;
    ts.tc1 = -(int64_t{1} << 55) - 3;
    ts.ts1 = 1234567;
    const std::string a = lines(decode(frameOf(t)))[0];
    const std::string b = lines(decode(frameOf(ts)))[0];
    CHECK(a.find("\"time_unix_usec\":\"1152921504606846977\"") != std::string::npos);
    CHECK(b.find("\"tc1\":\"-36028797018963971\"") != std::string::npos);
    CHECK(b.find("\"ts1\":1234567") != std::string::npos);
    CHECK(encode(a) == frameOf(t));
    CHECK(encode(b) == frameOf(ts));
}

TEST(EncodeDecode, CharArraysAreStringsAndOtherArraysAreArrays) {
    Statustext st;
    std::strcpy(st.text, "Takeoff \"ok\"");
    st.severity = 6;
    SetupSigning ss;
    ss.secret_key[0] = 9;
    ss.secret_key[31] = 200;
    const std::string a = lines(decode(frameOf(st)))[0];
    const std::string b = lines(decode(frameOf(ss)))[0];
    CHECK(a.find(R"("text":"Takeoff \"ok\"")") != std::string::npos);
    CHECK(b.find("\"secret_key\":[9,0,0") != std::string::npos);
    CHECK(b.find(",200]") != std::string::npos);
}

TEST(EncodeDecode, LeftOutFieldsEncodeAsZeroAndNameOrIdSelectsTheMessage) {
    const std::vector<uint8_t> byName = encode(R"({"seq":1,"sysid":2,"compid":3,"name":"COMMAND_LONG","fields":{"command":400,"param1":1}})");
    const std::vector<uint8_t> byId = encode(R"({"seq":1,"sysid":2,"compid":3,"msgid":76,"fields":{"param1":1.0,"command":400}})");
    CommandLong c;
    c.command = 400;
    c.param1 = 1.0f;
    uint8_t buf[kMaxFrameLen];
    const size_t n = encodeMessage(common::ByteSpan(buf, sizeof(buf)), FrameHeader{1, 2, 3}, c);
    CHECK(byName == std::vector<uint8_t>(buf, buf + n));
    CHECK(byId == byName);
}

TEST(EncodeDecode, BadLinesAreReportedWithTheirNumberAndSkipped) {
    int rc = 0;
    std::string errors;
    const std::string input =
        "{\"name\":\"HEARTBEAT\"}\n"
        "{\"name\":\"HEARTBEAT\",\"fields\":{\"type\":256}}\n"
        "{\"name\":\"NOPE\"}\n"
        "{\"name\":\"HEARTBEAT\",\"fields\":{\"typo\":1}}\n"
        "not json\n"
        "{\"name\":\"STATUSTEXT\",\"fields\":{\"text\":\"" + std::string(51, 'x') + "\"}}\n"
        "{\"name\":\"ATTITUDE\",\"fields\":{\"roll\":\"fast\"}}\n"
        "{\"name\":\"HEARTBEAT\",\"fields\":{\"custom_mode\":1.5}}\n"
        "{\"name\":\"HEARTBEAT\",\"msgid\":1}\n"
        "\n";
    const std::vector<uint8_t> out = encode(input, &rc, &errors);
    LONGS_EQUAL(1, rc);
    LONGS_EQUAL(kHeaderLenV2 + 1 + kChecksumLen, out.size());  // only line 1 (all-zero HEARTBEAT)
    CHECK(errors.find("line 2: field \"type\": value 256 out of range") != std::string::npos);
    CHECK(errors.find("line 3: unknown message name \"NOPE\"") != std::string::npos);
    CHECK(errors.find("line 4: HEARTBEAT has no field \"typo\"") != std::string::npos);
    CHECK(errors.find("line 5: column 1") != std::string::npos);
    CHECK(errors.find("line 6: field \"text\": string of 51 bytes") != std::string::npos);
    CHECK(errors.find("line 7: field \"roll\"") != std::string::npos);
    CHECK(errors.find("line 8: field \"custom_mode\": expected an integer") != std::string::npos);
    CHECK(errors.find("line 9:") != std::string::npos);
    CHECK(errors.find("line 10") == std::string::npos);
}

TEST(EncodeDecode, SummaryLineCountsAndIsSkippedByEncode) {
    std::vector<uint8_t> bytes = frameOf(Heartbeat{}, 0);
    std::vector<uint8_t> bad = frameOf(Heartbeat{}, 1);
    bad.back() ^= 0xFF;
    bytes.insert(bytes.end(), bad.begin(), bad.end());
    const std::string text = decode(bytes);
    const std::vector<std::string> out = lines(text);
    LONGS_EQUAL(2, out.size());
    CHECK(out[1].find("\"frames_ok\":1") != std::string::npos);
    CHECK(out[1].find("\"crc_errors\":1") != std::string::npos);
    CHECK(encode(text) == frameOf(Heartbeat{}, 0));
}

TEST(EncodeDecode, TlogTimestampsAreStripped) {
    // GIVEN two frames, each behind an 8-byte big-endian UNIX time in us (QGroundControl .tlog)
    std::vector<uint8_t> tlog;
    const uint64_t t0 = 1700000000ull * 1000000u;
    for (uint8_t i = 0; i < 2; ++i) {
        for (int b = 7; b >= 0; --b) tlog.push_back(static_cast<uint8_t>((t0 + i) >> (8 * b)));
        const std::vector<uint8_t> f = frameOf(Heartbeat{}, i);
        tlog.insert(tlog.end(), f.begin(), f.end());
    }
    CHECK(looksLikeTlog(tlog));
    CHECK_FALSE(looksLikeTlog(frameOf(Heartbeat{})));
    const std::vector<std::string> out = lines(decode(tlog, true));
    LONGS_EQUAL(3, out.size());
    CHECK(out[1].find("\"seq\":1") == 1);
    CHECK(out[2].find("\"bytes_skipped\":0") != std::string::npos);
}

TEST(EncodeDecode, UnknownMessageIsShownWithItsPayload) {
    std::vector<uint8_t> f = {kStxV2, 2, 0, 0, 5, 1, 1, 0x10, 0x27, 0, 0xAB, 0xCD, 0, 0};
    const std::string json = lines(decode(f))[0];
    CHECK(json.find("\"name\":\"UNKNOWN\",\"crc_ok\":false") != std::string::npos);
    CHECK(json.find("\"payload\":\"abcd\"") != std::string::npos);
    // AND encode refuses it by its id (no CRC_EXTRA to frame it with)
    int rc = 0;
    std::string errors;
    CHECK(encode(json, &rc, &errors).empty());
    CHECK(errors.find("line 1: unknown msgid 10000") != std::string::npos);
}

TEST(EncodeDecode, SignProducesFramesTheVerifierAccepts) {
    SignOptions opt;
    for (size_t i = 0; i < kSigningKeyLen; ++i) opt.key.bytes[i] = static_cast<uint8_t>(i * 5);
    opt.link_id = 4;
    opt.start_timestamp = 5000000u;
    std::vector<uint8_t> in = frameOf(Heartbeat{}, 0);
    const std::vector<uint8_t> second = frameOf(Attitude{}, 1);
    in.insert(in.end(), second.begin(), second.end());
    std::ostringstream out, err;
    LONGS_EQUAL(0, signBytes(in, opt, out, err));
    const std::string s = out.str();
    Parser parser;
    test::FrameCollector sink;
    parser.push(common::ConstByteSpan(reinterpret_cast<const uint8_t*>(s.data()), s.size()), sink);
    LONGS_EQUAL(2, sink.frames.size());
    Verifier verifier(opt.key, SignPolicy::kRequireSigned);
    verifier.setTime(opt.start_timestamp);
    for (size_t i = 0; i < 2; ++i) {
        const FrameView v = sink.view(i);
        LONGS_EQUAL(4, v.linkId());
        LONGS_EQUAL(static_cast<int>(Verdict::kAcceptedSigned), static_cast<int>(verifier.check(v)));
    }
    // AND decode shows them as signed
    const std::string json = lines(decode(std::vector<uint8_t>(s.begin(), s.end())))[0];
    CHECK(json.find("\"signed\":true,\"link_id\":4,\"sign_ts\":5000000") != std::string::npos);
}
