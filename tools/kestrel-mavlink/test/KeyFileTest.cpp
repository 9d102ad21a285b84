// SPDX-License-Identifier: MIT
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "CppUTest/TestHarness.h"
#include "tools/kestrel-mavlink/KeyFile.hpp"

using namespace kestrel_mavlink;

namespace {

std::string writeTemp(size_t bytes, mode_t mode) {
    char path[] = "/tmp/kestrel-keyXXXXXX";
    const int fd = mkstemp(path);
    for (size_t i = 0; i < bytes; ++i) {
        const unsigned char b = static_cast<unsigned char>(i + 1);
        if (write(fd, &b, 1) != 1) break;
    }
    close(fd);
    chmod(path, mode);
    return path;
}

}  // namespace

TEST_GROUP(KeyFile) {
    std::string path;
    uint8_t key[kKeyFileLen] = {};
    void teardown() override {
        if (!path.empty()) unlink(path.c_str());
    }
};

TEST(KeyFile, LoadsAPrivate32ByteFile) {
    path = writeTemp(32, 0600);
    const KeyFileResult r = loadKeyFile(path.c_str(), key);
    LONGS_EQUAL(static_cast<int>(common::Status::kOk), static_cast<int>(r.status));
    LONGS_EQUAL(1, key[0]);
    LONGS_EQUAL(32, key[31]);
}

TEST(KeyFile, RefusesGroupOrWorldReadable) {
    path = writeTemp(32, 0644);
    const KeyFileResult r = loadKeyFile(path.c_str(), key);
    LONGS_EQUAL(static_cast<int>(common::Status::kInvalid), static_cast<int>(r.status));
    CHECK(std::strstr(r.message, "permissions 0644 are wider than 0600") != nullptr);
    CHECK(std::strstr(r.message, path.c_str()) != nullptr);
    LONGS_EQUAL(0, key[0]);
}

TEST(KeyFile, RefusesOwnerExecuteToo) {
    path = writeTemp(32, 0700);
    LONGS_EQUAL(static_cast<int>(common::Status::kInvalid), static_cast<int>(loadKeyFile(path.c_str(), key).status));
}

TEST(KeyFile, RefusesWrongSize) {
    path = writeTemp(31, 0600);
    const KeyFileResult r = loadKeyFile(path.c_str(), key);
    LONGS_EQUAL(static_cast<int>(common::Status::kInvalid), static_cast<int>(r.status));
    CHECK(std::strstr(r.message, "31 bytes") != nullptr);
}

TEST(KeyFile, MissingFileIsNotOpen) {
    const KeyFileResult r = loadKeyFile("/nonexistent/kestrel.key", key);
    LONGS_EQUAL(static_cast<int>(common::Status::kNotOpen), static_cast<int>(r.status));
}
