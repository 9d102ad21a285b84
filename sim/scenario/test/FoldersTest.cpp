// SPDX-License-Identifier: MIT
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "sim/scenario/Folders.hpp"
#include "sim/scenario/test/TestFiles.hpp"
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
    std::unique_ptr<sim::scenario::test::TempFolder> tmp;
    std::string root;
    void setup() override {
        tmp = std::make_unique<sim::scenario::test::TempFolder>("kestrel-folders");
        root = tmp->path();
        CHECK_FALSE(root.empty());
    }
    void teardown() override { tmp.reset(); }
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
