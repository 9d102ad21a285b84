// SPDX-License-Identifier: MIT
// The .params file: QGroundControl's layout, malformed lines, persistence across a restart,
// atomic replacement and permissions.
#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hal/params/ParamFile.hpp"
#include "mavlink_gen/services/test/ParamPeer.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using hal::params::loadParamFile;
using hal::params::loadParams;
using hal::params::saveParamFile;

namespace {
std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
void spit(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }
mode_t modeOf(const std::string& path) {
    struct stat st {};
    ::stat(path.c_str(), &st);
    return st.st_mode & 07777;
}
}  // namespace

TEST_GROUP(ParamFile) {
    services_test::ParamFixture fx;
    std::string dir;
    void setup() override {
        CHECK(fx.server.init() == common::Status::kOk);
        char tmpl[] = "/tmp/kestrel-params-XXXXXX";
        dir = ::mkdtemp(tmpl);
    }
    void teardown() override { std::filesystem::remove_all(dir); }
    hal::params::ParamLoadResult loadText(const std::string& text) {
        std::istringstream in(text);
        return loadParams(in, fx.server);
    }
};

TEST(ParamFile, WritesQGroundControlsLayout) {
    const std::string text = hal::params::formatParams(fx.server);
    const std::string head =
        "# Onboard parameters for Vehicle 1\n#\n# Stack: kestrel\n# Vehicle: Onboard computer\n#\n"
        "# Vehicle-Id Component-Id Name Value Type\n";
    STRCMP_EQUAL(head.c_str(), text.substr(0, head.size()).c_str());
    // Rows sorted by name, values as numbers, MAV_PARAM_TYPE in the last column.
    const std::string rows =
        "1\t191\tKST_ALT_MAX\t60\t9\n1\t191\tKST_ALT_MIN\t2\t9\n1\t191\tKST_COUNT\t7\t6\n1\t191\tKST_HAS_NET\t0\t1\n"
        "1\t191\tKST_K1\t1.5\t9\n1\t191\tKST_PROFILE\t1\t1\n1\t191\tKST_SPEED_MAX_XY\t5\t9\n";
    STRCMP_EQUAL(rows.c_str(), text.substr(head.size()).c_str());
}

TEST(ParamFile, VersionLinesWhenGiven) {
    hal::params::ParamFileHeader h;
    h.version = "0.3.0";
    h.git_revision = "abc123";
    const std::string text = hal::params::formatParams(fx.server, h);
    CHECK(text.find("# Version: 0.3.0\n# Git Revision: abc123\n#\n") != std::string::npos);
}

TEST(ParamFile, ValuesSurviveARestart) {
    // GIVEN values changed in flight and saved
    CHECK(fx.server.setValue(0, 0.7) == mavlink_gen::services::SetResult::kOk);  // not exact in binary
    CHECK(fx.server.setValue(4, -42) == mavlink_gen::services::SetResult::kOk);
    CHECK(fx.server.setValue(6, 1) == mavlink_gen::services::SetResult::kOk);
    CHECK(fx.server.setValue(3, 12.125) == mavlink_gen::services::SetResult::kOk);
    std::string err;
    const std::string path = dir + "/kestrel.params";
    CHECK_TRUE(saveParamFile(path, fx.server, &err));
    // WHEN a new server starts with defaults and loads the file
    services_test::ParamFixture restarted;
    CHECK(restarted.server.init() == common::Status::kOk);
    const auto r = loadParamFile(path, restarted.server);
    // THEN every value is back, bit for bit, and nothing needs saving
    CHECK_TRUE(r.opened);
    LONGS_EQUAL(0, r.errors.size());
    LONGS_EQUAL(7, r.applied);
    CHECK_EQUAL(0.7f, restarted.t.k1);
    LONGS_EQUAL(-42, restarted.t.count);
    CHECK_TRUE(restarted.t.has_net);
    CHECK_EQUAL(12.125f, restarted.t.speed16);
    CHECK_FALSE(restarted.server.dirty());
}

TEST(ParamFile, MalformedLinesAreReportedByNumberAndKeepTheirDefaults) {
    const auto r = loadText(
        "# Onboard parameters for Vehicle 1\n"      // 1
        "1\t191\tKST_K1\t2.5\t9\n"                  // 2 good
        "1\t191\tKST_ALT_MAX\t70\n"                 // 3 four fields
        "1\t191\tKST_ALT_MIN\tabc\t9\n"             // 4 bad number
        "1\t191\tKST_COUNT\t5\t77\n"                // 5 unknown type
        "1\t191\tKST_NOPE\t1\t9\n"                  // 6 unknown name
        "1\t191\tKST_SPEED_MAX_XY\t25\t9\n"         // 7 out of range
        "1\t191\tKST_PROFILE\t0\t9\n"               // 8 type mismatch
        "1\t191\tKST_COUNT\t2.5\t6\n"               // 9 not an integer
        "x\t191\tKST_COUNT\t1\t6\n"                 // 10 bad vehicle id
        "1\t191\tKST_HAS_NET\t1\t1\n");             // 11 good
    LONGS_EQUAL(2, r.applied);
    LONGS_EQUAL(8, r.errors.size());
    const size_t lines[] = {3, 4, 5, 6, 7, 8, 9, 10};
    for (size_t i = 0; i < 8; ++i) LONGS_EQUAL(lines[i], r.errors[i].line);
    STRCMP_EQUAL("expected 5 tab-separated fields, found 4", r.errors[0].message.c_str());
    STRCMP_EQUAL("unknown parameter 'KST_NOPE'", r.errors[3].message.c_str());
    STRCMP_EQUAL("KST_SPEED_MAX_XY refused: out of range", r.errors[4].message.c_str());
    STRCMP_EQUAL("type mismatch for KST_PROFILE: file has 9, parameter is 1", r.errors[5].message.c_str());
    DOUBLES_EQUAL(2.5, fx.t.k1, 0);
    CHECK_TRUE(fx.t.has_net);
    DOUBLES_EQUAL(60.0, fx.t.alt_max_m, 0);
    DOUBLES_EQUAL(5.0, fx.t.speed16, 0);
    LONGS_EQUAL(7, fx.t.count);
    STRCMP_EQUAL("f.params:4: bad value 'abc' for KST_ALT_MIN", hal::params::describe(r.errors[1], "f.params").c_str());
}

TEST(ParamFile, LaterLineNumbersAreCountedThroughCommentsAndBlanks) {
    const auto r = loadText("#\n\n   \n1\t191\tKST_K1\t99\t9\n");
    LONGS_EQUAL(1, r.errors.size());
    LONGS_EQUAL(4, r.errors[0].line);
}

TEST(ParamFile, AWholeVehicleFileFromQGroundControlLoadsOurRows) {
    const auto r = loadText(
        "# Onboard parameters for Vehicle 1\r\n#\r\n# Stack: PX4 Pro\r\n# Vehicle: Multi-Rotor\r\n"
        "# Vehicle-Id Component-Id Name Value Type\r\n"
        "1\t1\tMPC_XY_VEL_MAX\t12.000000000000000000\t9\r\n"
        "1\t1\tSYS_AUTOSTART\t4001\t6\r\n"
        "1\t191\tKST_K1\t0.699999988079071045\t9\r\n");
    LONGS_EQUAL(0, r.errors.size());
    LONGS_EQUAL(2, r.other_components);
    LONGS_EQUAL(1, r.applied);
    CHECK_EQUAL(0.7f, fx.t.k1);
}

TEST(ParamFile, RowsThatDependOnLaterRowsStillLoad) {
    // KST_ALT_MIN = 70 is only valid once KST_ALT_MAX = 80, two lines further down.
    const auto r = loadText("1\t191\tKST_ALT_MIN\t70\t9\n1\t191\tKST_K1\t2\t9\n1\t191\tKST_ALT_MAX\t80\t9\n");
    LONGS_EQUAL(0, r.errors.size());
    DOUBLES_EQUAL(70.0, fx.t.alt_min_m, 0);
    DOUBLES_EQUAL(80.0, fx.t.alt_max_m, 0);
}

TEST(ParamFile, AnImpossibleCombinationIsReportedWithTheServersReason) {
    const auto r = loadText("1\t191\tKST_ALT_MAX\t50\t9\n1\t191\tKST_ALT_MIN\t55\t9\n");
    LONGS_EQUAL(1, r.errors.size());
    LONGS_EQUAL(2, r.errors[0].line);
    STRCMP_EQUAL("KST_ALT_MIN refused: KST_ALT_MIN must be below KST_ALT_MAX", r.errors[0].message.c_str());
    DOUBLES_EQUAL(2.0, fx.t.alt_min_m, 0);
}

TEST(ParamFile, MissingFileKeepsDefaultsAndSaysSo) {
    const auto r = loadParamFile(dir + "/absent.params", fx.server);
    CHECK_FALSE(r.opened);
    LONGS_EQUAL(1, r.errors.size());
    LONGS_EQUAL(0, r.errors[0].line);
    CHECK(r.errors[0].message.find("No such file") != std::string::npos);
    DOUBLES_EQUAL(1.5, fx.t.k1, 0);
}

TEST(ParamFile, SaveIntoAMissingFolderFailsWithAReason) {
    std::string err;
    CHECK_FALSE(saveParamFile(dir + "/no/such/dir/k.params", fx.server, &err));
    CHECK(err.find("temporary file") != std::string::npos);
}

TEST(ParamFile, AFailedWriteLeavesTheOldFileIntact) {
    const std::string path = dir + "/kestrel.params";
    std::string err;
    CHECK_TRUE(saveParamFile(path, fx.server, &err));
    const std::string before = slurp(path);
    CHECK(fx.server.setValue(0, 3.0) == mavlink_gen::services::SetResult::kOk);
    // GIVEN a file-size limit far below the file (the disk-full path, and it binds root too)
    struct rlimit old {};
    getrlimit(RLIMIT_FSIZE, &old);
    struct rlimit tiny = old;
    tiny.rlim_cur = 64;
    auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    setrlimit(RLIMIT_FSIZE, &tiny);
    const bool ok = saveParamFile(path, fx.server, &err);
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, old_handler);
    // THEN the save fails, says why, and the old file and folder are as they were
    CHECK_FALSE(ok);
    CHECK(err.find("write failed") != std::string::npos);
    STRCMP_EQUAL(before.c_str(), slurp(path).c_str());
    size_t entries = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        (void)e;
        ++entries;
    }
    LONGS_EQUAL(1, entries);  // the temporary was removed
}

TEST(ParamFile, ReplacingKeepsTheFilesPermissionsAndANewFileIs0644) {
    const std::string fresh = dir + "/fresh.params";
    std::string err;
    CHECK_TRUE(saveParamFile(fresh, fx.server, &err));
    LONGS_EQUAL(0644, modeOf(fresh));
    const std::string path = dir + "/kept.params";
    spit(path, "# old\n");
    ::chmod(path.c_str(), 0640);
    CHECK_TRUE(saveParamFile(path, fx.server, &err));
    LONGS_EQUAL(0640, modeOf(path));
    CHECK(slurp(path).find("KST_K1") != std::string::npos);
}

TEST(ParamFile, JunkNeverCrashesAndIsReportedLineByLine) {
    std::string text = "1\t191\tKST_K1\t1e999\t9\n";       // 1 overflows
    text += "1\t191\tKST_K1\tnan\t9\n";                     // 2 not finite
    text += std::string("\x01\xff\0\t\t\t\t", 8) + "\n";    // 3 binary, five empty-ish fields
    text += std::string(100000, 'A') + "\n";                // 4 one huge field
    text += "1\t191\t" + std::string(40, 'K') + "\t1\t9\n"; // 5 name longer than 16
    text += "1\t191\tKST_K1\t 2\t9\n";                      // 6 padded number
    text += "1\t191\tKST_K1\t3\t9";                         // 7 good, no final newline
    const auto r = loadText(text);
    LONGS_EQUAL(6, r.errors.size());
    for (size_t i = 0; i < 6; ++i) LONGS_EQUAL(i + 1, r.errors[i].line);
    STRCMP_EQUAL("KST_K1 refused: not a finite number", r.errors[1].message.c_str());
    LONGS_EQUAL(1, r.applied);
    DOUBLES_EQUAL(3.0, fx.t.k1, 0);
}
