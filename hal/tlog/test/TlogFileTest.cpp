// SPDX-License-Identifier: MIT
// .tlog recording: the record layout, reading back with the parser, buffering, a full disk, and
// the router tap.
#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "hal/tlog/TlogFile.hpp"
#include "mavlink/Messages.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/Parser.hpp"
#include "mavlink_gen/services/Router.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using hal::tlog::TlogWriter;
using Bytes = std::vector<uint8_t>;

namespace {
Bytes heartbeat(uint8_t seq, uint8_t compid = 1) {
    uint8_t buf[mavlink_gen::kMaxFrameLen];
    const size_t n = mavlink_gen::encodeMessage(common::ByteSpan(buf, sizeof buf),
                                                mavlink_gen::FrameHeader{seq, 1, compid}, mavlink_gen::Heartbeat{});
    return Bytes(buf, buf + n);
}
Bytes fileBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
struct Count final : mavlink_gen::FrameSink {
    size_t frames = 0;
    void onFrame(const mavlink_gen::FrameView&) noexcept override { ++frames; }
};
struct Null final : mavlink_gen::services::LinkOutput {
    bool write(common::ConstByteSpan) noexcept override { return true; }
};
}  // namespace

TEST_GROUP(Tlog) {
    std::string dir;
    std::string path;
    void setup() override {
        char tmpl[] = "/tmp/kestrel-tlog-XXXXXX";
        dir = ::mkdtemp(tmpl);
        path = dir + "/t.tlog";
    }
    void teardown() override { std::filesystem::remove_all(dir); }
};

TEST(Tlog, EachFrameFollowsItsBigEndianMicrosecondStamp) {
    TlogWriter w;
    std::string err;
    CHECK_TRUE(w.open(path, &err));
    const Bytes f = heartbeat(0);
    w.write(0x0102030405060708ull, common::ConstByteSpan(f.data(), f.size()));
    w.close();
    const Bytes b = fileBytes(path);
    LONGS_EQUAL(8 + f.size(), b.size());
    for (uint8_t i = 0; i < 8; ++i) LONGS_EQUAL(i + 1, b[i]);
    CHECK(Bytes(b.begin() + 8, b.end()) == f);
}

TEST(Tlog, ReadsBackAndParses) {
    TlogWriter w;
    std::string err;
    CHECK_TRUE(w.open(path, &err));
    const uint64_t t0 = 1765670400000000ull;  // 2025-12-14, a real-looking stamp
    for (uint8_t i = 0; i < 50; ++i) {
        const Bytes f = heartbeat(i);
        w.write(t0 + i * 50000ull, common::ConstByteSpan(f.data(), f.size()));
    }
    w.close();
    LONGS_EQUAL(50, w.stats().frames_written);
    std::vector<hal::tlog::TlogRecord> recs;
    CHECK_TRUE(hal::tlog::readTlog(path, recs, &err));
    LONGS_EQUAL(50, recs.size());
    Count count;
    for (size_t i = 0; i < recs.size(); ++i) {
        CHECK_EQUAL(t0 + i * 50000ull, recs[i].unix_us);
        mavlink_gen::Parser p;
        p.push(common::ConstByteSpan(recs[i].frame.data(), recs[i].frame.size()), count);
    }
    LONGS_EQUAL(50, count.frames);
    // The parser also finds every frame in the raw file, stamps and all.
    Count raw;
    mavlink_gen::Parser p;
    const Bytes b = fileBytes(path);
    p.push(common::ConstByteSpan(b.data(), b.size()), raw);
    p.flush(raw);
    LONGS_EQUAL(50, raw.frames);
}

TEST(Tlog, WritesAreBufferedUntilFullOrFlushed) {
    TlogWriter w(4096);
    std::string err;
    CHECK_TRUE(w.open(path, &err));
    const Bytes f = heartbeat(0);
    w.write(1, common::ConstByteSpan(f.data(), f.size()));
    LONGS_EQUAL(0, fileBytes(path).size());
    CHECK_TRUE(w.flush());
    LONGS_EQUAL(8 + f.size(), fileBytes(path).size());
    for (int i = 0; i < 200; ++i) w.write(2, common::ConstByteSpan(f.data(), f.size()));  // > 4 KiB
    CHECK(fileBytes(path).size() > 8 + f.size());
}

TEST(Tlog, AFullDiskIsCountedAndTheFileStaysReadable) {
    TlogWriter w(1024);
    std::string err;
    CHECK_TRUE(w.open(path, &err));
    struct rlimit old {};
    getrlimit(RLIMIT_FSIZE, &old);
    struct rlimit small = old;
    small.rlim_cur = 2500;  // room for two buffers, then "full"
    auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    setrlimit(RLIMIT_FSIZE, &small);
    const Bytes f = heartbeat(0);
    for (int i = 0; i < 500; ++i) w.write(static_cast<uint64_t>(i), common::ConstByteSpan(f.data(), f.size()));
    w.close();
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, old_handler);
    const auto& s = w.stats();
    CHECK(s.write_errors > 0);
    CHECK(s.frames_dropped > 0);
    LONGS_EQUAL(500, s.frames_written + s.frames_dropped);
    LONGS_EQUAL(EFBIG, s.last_errno);
    std::vector<hal::tlog::TlogRecord> recs;
    CHECK_TRUE(hal::tlog::readTlog(path, recs, &err));  // whole records only
    LONGS_EQUAL(s.frames_written, recs.size());
}

TEST(Tlog, OpenFailureIsReportedAndWritesAreDropped) {
    TlogWriter w;
    std::string err;
    CHECK_FALSE(w.open(dir + "/no/such/t.tlog", &err));
    CHECK(err.find("No such file") != std::string::npos);
    const Bytes f = heartbeat(0);
    w.write(1, common::ConstByteSpan(f.data(), f.size()));
    LONGS_EQUAL(1, w.stats().frames_dropped);
}

TEST(Tlog, TapRecordsEveryRoutedFrameOnceInUnixTime) {
    TlogWriter w;
    std::string err;
    CHECK_TRUE(w.open(path, &err));
    hal::tlog::TlogTap tap(w, 1000000000000000);
    mavlink_gen::services::Router router;
    Null a, b, c;
    router.addLink(a);
    router.addLink(b);
    router.addLink(c);
    router.setTap(&tap);
    const Bytes f = heartbeat(3);
    router.input(0, common::ConstByteSpan(f.data(), f.size()), 5);
    router.input(1, common::ConstByteSpan(f.data(), f.size()), 6);  // the same frame over a second radio
    const Bytes g = heartbeat(0, 191);
    router.input(2, common::ConstByteSpan(g.data(), g.size()), 7);
    w.close();
    std::vector<hal::tlog::TlogRecord> recs;
    CHECK_TRUE(hal::tlog::readTlog(path, recs, &err));
    LONGS_EQUAL(2, recs.size());
    CHECK_EQUAL(1000000000000005ull, recs[0].unix_us);
    CHECK(recs[0].frame == f);
    CHECK(recs[1].frame == g);
}

TEST(Tlog, ATruncatedRecordIsReported) {
    const Bytes f = heartbeat(0);
    Bytes b(8, 0);
    b.insert(b.end(), f.begin(), f.end() - 3);
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
    std::vector<hal::tlog::TlogRecord> recs;
    std::string err;
    CHECK_FALSE(hal::tlog::readTlog(path, recs, &err));
    STRCMP_EQUAL("bad or truncated record at byte 0", err.c_str());
}
