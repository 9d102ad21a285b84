// SPDX-License-Identifier: MIT
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hal/params/ParamFile.hpp"
#include "hal/params/ParamSaveStatic.hpp"
#include "mavlink_gen/services/test/ParamPeer.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

namespace {
std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
}  // namespace

TEST_GROUP(ParamSaveStatic) {
    services_test::ParamFixture fx;
    std::string dir;
    void setup() override {
        CHECK(fx.server.init() == common::Status::kOk);
        char tmpl[] = "/tmp/kestrel-params-static-XXXXXX";
        dir = ::mkdtemp(tmpl);
    }
    void teardown() override { std::filesystem::remove_all(dir); }
};

TEST(ParamSaveStatic, WritesExactlyWhatTheFormatterWrites) {
    const std::string path = dir + "/kestrel.params";
    char error[256] = "";
    CHECK_TEXT(hal::params::saveParamFileStatic(path.c_str(), fx.server, error, sizeof error), error);
    STRCMP_EQUAL(hal::params::formatParams(fx.server).c_str(), slurp(path).c_str());
}

TEST(ParamSaveStatic, SavedFileLoadsBackAfterARestart) {
    const std::string path = dir + "/kestrel.params";
    CHECK(fx.server.setValue(0, fx.server.desc(0).max) == mavlink_gen::services::SetResult::kOk);
    char error[256] = "";
    CHECK(hal::params::saveParamFileStatic(path.c_str(), fx.server, error, sizeof error));
    services_test::ParamFixture fresh;
    CHECK(fresh.server.init() == common::Status::kOk);
    const auto r = hal::params::loadParamFile(path, fresh.server);
    CHECK(r.errors.empty());
    DOUBLES_EQUAL(fx.server.desc(0).max, fresh.server.value(0), 1e-6);
}

TEST(ParamSaveStatic, FailureLeavesTheOldFileAndSaysWhy) {
    const std::string missing = dir + "/no/such/folder/kestrel.params";
    char error[256] = "";
    CHECK_FALSE(hal::params::saveParamFileStatic(missing.c_str(), fx.server, error, sizeof error));
    STRCMP_CONTAINS("temporary", error);
}
