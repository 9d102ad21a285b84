// SPDX-License-Identifier: MIT
#include "vision/Crc32.hpp"

#include <cstring>

#include "CppUTest/TestHarness.h"

TEST_GROUP(Crc32){};

TEST(Crc32, StandardCheckValue) {
    // GIVEN the catalogue's check input THEN CRC-32/IEEE gives 0xCBF43926
    const char* s = "123456789";
    UNSIGNED_LONGS_EQUAL(0xCBF43926u, vision::crc32(reinterpret_cast<const uint8_t*>(s), 9));
}

TEST(Crc32, EmptyIsZeroAndUpdateChains) {
    UNSIGNED_LONGS_EQUAL(0u, vision::crc32(nullptr, 0));
    const uint8_t* s = reinterpret_cast<const uint8_t*>("123456789");
    const uint32_t part = vision::crc32Update(0, s, 4);
    UNSIGNED_LONGS_EQUAL(0xCBF43926u, vision::crc32Update(part, s + 4, 5));
}

TEST(Crc32, DetectsASingleBitFlip) {
    uint8_t data[64];
    for (size_t i = 0; i < sizeof data; ++i) data[i] = static_cast<uint8_t>(i * 37);
    const uint32_t before = vision::crc32(data, sizeof data);
    data[17] ^= 0x08;
    CHECK(before != vision::crc32(data, sizeof data));
}
