// SPDX-License-Identifier: MIT
#include <cstring>

#include "CppUTest/TestHarness.h"
#include "mavlink_gen/Sha256.hpp"

using mavlink_gen::Sha256;

namespace {

void digestOf(const char* text, size_t len, uint8_t out[32]) {
    Sha256 sha;
    sha.update(reinterpret_cast<const uint8_t*>(text), len);
    sha.finish(out);
}

}  // namespace

TEST_GROUP(Sha256){};

// NIST FIPS 180-4 example vectors.
TEST(Sha256, Abc) {
    const uint8_t expected[32] = {0xba, 0x78, 0x16, 0xbf, 0x8f, 0x01, 0xcf, 0xea, 0x41, 0x41, 0x40, 0xde, 0x5d, 0xae, 0x22, 0x23,
                                  0xb0, 0x03, 0x61, 0xa3, 0x96, 0x17, 0x7a, 0x9c, 0xb4, 0x10, 0xff, 0x61, 0xf2, 0x00, 0x15, 0xad};
    uint8_t d[32];
    digestOf("abc", 3, d);
    MEMCMP_EQUAL(expected, d, 32);
}

TEST(Sha256, EmptyString) {
    const uint8_t expected[32] = {0xe3, 0xb0, 0xc4, 0x42, 0x98, 0xfc, 0x1c, 0x14, 0x9a, 0xfb, 0xf4, 0xc8, 0x99, 0x6f, 0xb9, 0x24,
                                  0x27, 0xae, 0x41, 0xe4, 0x64, 0x9b, 0x93, 0x4c, 0xa4, 0x95, 0x99, 0x1b, 0x78, 0x52, 0xb8, 0x55};
    uint8_t d[32];
    digestOf("", 0, d);
    MEMCMP_EQUAL(expected, d, 32);
}

TEST(Sha256, TwoBlockMessage448Bits) {
    const char* text = "abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq";
    const uint8_t expected[32] = {0x24, 0x8d, 0x6a, 0x61, 0xd2, 0x06, 0x38, 0xb8, 0xe5, 0xc0, 0x26, 0x93, 0x0c, 0x3e, 0x60, 0x39,
                                  0xa3, 0x3c, 0xe4, 0x59, 0x64, 0xff, 0x21, 0x67, 0xf6, 0xec, 0xed, 0xd4, 0x19, 0xdb, 0x06, 0xc1};
    uint8_t d[32];
    digestOf(text, std::strlen(text), d);
    MEMCMP_EQUAL(expected, d, 32);
}

TEST(Sha256, OneMillionA) {
    // GIVEN 1,000,000 'a' fed in uneven chunks (exercises block carry-over)
    const uint8_t expected[32] = {0xcd, 0xc7, 0x6e, 0x5c, 0x99, 0x14, 0xfb, 0x92, 0x81, 0xa1, 0xc7, 0xe2, 0x84, 0xd7, 0x3e, 0x67,
                                  0xf1, 0x80, 0x9a, 0x48, 0xa4, 0x97, 0x20, 0x0e, 0x04, 0x6d, 0x39, 0xcc, 0xc7, 0x11, 0x2c, 0xd0};
    uint8_t chunk[997];
    std::memset(chunk, 'a', sizeof(chunk));
    Sha256 sha;
    size_t left = 1000000;
    while (left > 0) {
        const size_t n = left < sizeof(chunk) ? left : sizeof(chunk);
        sha.update(chunk, n);
        left -= n;
    }
    uint8_t d[32];
    sha.finish(d);
    MEMCMP_EQUAL(expected, d, 32);
}

TEST(Sha256, ResetAllowsReuse) {
    Sha256 sha;
    sha.update(reinterpret_cast<const uint8_t*>("xyz"), 3);
    uint8_t d[32];
    sha.finish(d);
    sha.reset();
    sha.update(reinterpret_cast<const uint8_t*>("abc"), 3);
    sha.finish(d);
    LONGS_EQUAL(0xba, d[0]);
    LONGS_EQUAL(0xad, d[31]);
}
