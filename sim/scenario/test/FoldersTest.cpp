// SPDX-License-Identifier: MIT
#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "sim/scenario/Folders.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using sim::scenario::makeFolders;

namespace {
bool isFolder(const std::string& p) {
    struct stat st {};
    return stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}
}  // namespace

TEST_GROUP(Folders) {
    std::string root;
    void setup() override {
        char tmpl[] = "/tmp/kestrel-folders-XXXXXX";
        CHECK(mkdtemp(tmpl) != nullptr);
        root = tmpl;
    }
    void teardown() override { CHECK_EQUAL(0, std::system(("rm -rf '" + root + "'").c_str())); }
};

TEST(Folders, MakesEveryMissingFolderOnTheWayAndAcceptsOnesThatExist) {
    const std::string deep = root + "/data/synth/images";
    CHECK_FALSE(isFolder(root + "/data"));
    CHECK_TRUE(makeFolders(deep));
    CHECK_TRUE(isFolder(root + "/data/synth"));
    CHECK_TRUE(isFolder(deep));
    CHECK_TRUE(makeFolders(deep));             // already there
    CHECK_TRUE(makeFolders(root + "/data/"));  // a trailing slash
}

TEST(Folders, FailsWhereAFileStandsInThePathOrThePathIsEmpty) {
    const std::string file = root + "/plain";
    FILE* f = std::fopen(file.c_str(), "w");
    CHECK(f != nullptr);
    std::fclose(f);
    CHECK_FALSE(makeFolders(file));
    CHECK_FALSE(makeFolders(file + "/below"));
    CHECK_FALSE(makeFolders(""));
}
