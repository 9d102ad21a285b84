// SPDX-License-Identifier: MIT
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

#include "hal/sim/PnmFile.hpp"

#include "CppUTest/TestHarness.h"

using common::Status;
using hal::sim::Image;
using hal::sim::readPnm;

TEST_GROUP(PnmFile) {
    char path[64] = "";
    uint8_t storage[64] = {};
    Image img;

    void setup() override {
        std::snprintf(path, sizeof path, "/tmp/kestrel-pnm-XXXXXX");
        const int fd = mkstemp(path);
        CHECK(fd >= 0);
        ::close(fd);
    }
    void teardown() override { ::unlink(path); }
    void writeFile(const void* bytes, size_t n) {
        std::FILE* f = std::fopen(path, "wb");
        CHECK(f != nullptr);
        LONGS_EQUAL(n, std::fwrite(bytes, 1, n, f));
        std::fclose(f);
    }
};

TEST(PnmFile, ReadsGreyPgmWithComments) {
    // GIVEN a 3x2 P5 file with a comment in its header
    const char file[] = "P5\n# made by hand\n3 2\n255\n\x01\x02\x03\x04\x05\x06";
    writeFile(file, sizeof file - 1);
    // WHEN it is read THEN the image views the storage with the right geometry and pixels
    CHECK(readPnm(path, common::ByteSpan(storage), img) == Status::kOk);
    LONGS_EQUAL(3, img.width_px);
    LONGS_EQUAL(2, img.height_px);
    LONGS_EQUAL(3, img.stride_bytes);
    CHECK(img.format == hal::PixelFormat::kGray8);
    POINTERS_EQUAL(storage, img.data);
    MEMCMP_EQUAL("\x01\x02\x03\x04\x05\x06", storage, 6);
}

TEST(PnmFile, ReadsRgbPpm) {
    const char file[] = "P6 2 1 255 \xff\x00\x00\x00\xff\x00";
    writeFile(file, sizeof file - 1);
    CHECK(readPnm(path, common::ByteSpan(storage), img) == Status::kOk);
    CHECK(img.format == hal::PixelFormat::kRgb24);
    LONGS_EQUAL(6, img.stride_bytes);
    LONGS_EQUAL(0xff, storage[0]);
    LONGS_EQUAL(0xff, storage[4]);
}

TEST(PnmFile, MissingFileIsNotOpen) {
    CHECK(readPnm("/tmp/kestrel-no-such-image.pgm", common::ByteSpan(storage), img) == Status::kNotOpen);
}

TEST(PnmFile, TruncatedOrForeignFilesAreInvalid) {
    const char truncated[] = "P5\n4 4\n255\n\x01\x02";
    writeFile(truncated, sizeof truncated - 1);
    CHECK(readPnm(path, common::ByteSpan(storage), img) == Status::kInvalid);
    const char ascii[] = "P2\n1 1\n255\n7\n";
    writeFile(ascii, sizeof ascii - 1);
    CHECK(readPnm(path, common::ByteSpan(storage), img) == Status::kInvalid);
    const char deep[] = "P5\n1 1\n65535\n\x00\x01";
    writeFile(deep, sizeof deep - 1);
    CHECK(readPnm(path, common::ByteSpan(storage), img) == Status::kInvalid);
}

TEST(PnmFile, StorageTooSmallIsFull) {
    const char file[] = "P5\n10 10\n255\n";
    writeFile(file, sizeof file - 1);
    CHECK(readPnm(path, common::ByteSpan(storage), img) == Status::kFull);
}
