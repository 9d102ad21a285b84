// SPDX-License-Identifier: MIT
#include "hal/test/SerialContract.hpp"

#include <cstdint>
#include <vector>

#include "CppUTest/TestHarness.h"

namespace hal::test {

using common::Status;

namespace {

constexpr uint32_t kMaxIdlePasses = 100000;  // bounds an in-memory link that never progresses

std::vector<uint8_t> pattern(size_t n, uint8_t seed) {
    std::vector<uint8_t> v(n);
    for (size_t i = 0; i < n; ++i) v[i] = static_cast<uint8_t>(seed + i * 7u + (i >> 8));
    return v;
}

// Writes everything into `from` while draining `to`, as a real link's two ends would run.
// Every status must agree with its count: kOk means n > 0, kWouldBlock means n == 0.
std::vector<uint8_t> transfer(SerialRig& rig, SerialPort& from, SerialPort& to, const std::vector<uint8_t>& data) {
    std::vector<uint8_t> got;
    uint8_t chunk[512];
    size_t sent = 0;
    uint32_t idle = 0;
    while (got.size() < data.size()) {
        bool progress = false;
        if (sent < data.size()) {
            size_t n = 0;
            const Status s = from.write(common::ConstByteSpan(data.data() + sent, data.size() - sent), n);
            CHECK(s == Status::kOk || s == Status::kWouldBlock);
            CHECK((s == Status::kOk) == (n > 0));
            CHECK(n <= data.size() - sent);
            sent += n;
            progress = progress || n > 0;
        }
        size_t n = 0;
        const Status s = to.read(common::ByteSpan(chunk), n);
        CHECK(s == Status::kOk || s == Status::kWouldBlock);
        CHECK((s == Status::kOk) == (n > 0));
        got.insert(got.end(), chunk, chunk + n);
        progress = progress || n > 0;
        if (!progress) {
            CHECK_TEXT(rig.wait() && ++idle < kMaxIdlePasses, "link stalled before all bytes arrived");
        }
    }
    return got;
}

}  // namespace

void serialEmptyReadIsWouldBlockWithZero(SerialRig& rig) {
    // GIVEN a fresh link with nothing sent
    CHECK(rig.open());
    uint8_t buf[16];
    size_t n = 123;
    // WHEN either end reads THEN kWouldBlock with n == 0, not an error and not a stale count
    CHECK(rig.a().read(common::ByteSpan(buf), n) == Status::kWouldBlock);
    LONGS_EQUAL(0, n);
    n = 123;
    CHECK(rig.b().read(common::ByteSpan(buf), n) == Status::kWouldBlock);
    LONGS_EQUAL(0, n);
}

void serialRoundTripsBothWays(SerialRig& rig) {
    // GIVEN a link WHEN a MAVLink-sized message goes a->b and a different one b->a
    CHECK(rig.open());
    const std::vector<uint8_t> ab = pattern(280, 0xFD);
    const std::vector<uint8_t> ba = pattern(17, 0x55);
    // THEN each arrives whole, in order, at the other end only
    CHECK(transfer(rig, rig.a(), rig.b(), ab) == ab);
    CHECK(transfer(rig, rig.b(), rig.a(), ba) == ba);
    uint8_t buf[8];
    size_t n = 0;
    CHECK(rig.a().read(common::ByteSpan(buf), n) == Status::kWouldBlock);
    CHECK(rig.b().read(common::ByteSpan(buf), n) == Status::kWouldBlock);
}

void serialCarriesA4KiBBurstIntact(SerialRig& rig) {
    // GIVEN a 4 KiB burst (a log download or parameter dump) WHEN it is pushed through
    CHECK(rig.open());
    const std::vector<uint8_t> burst = pattern(4096, 1);
    // THEN every byte arrives, in order, in both directions
    CHECK(transfer(rig, rig.a(), rig.b(), burst) == burst);
    const std::vector<uint8_t> back = pattern(4096, 99);
    CHECK(transfer(rig, rig.b(), rig.a(), back) == back);
}

void serialReportsPartialWritesTruthfully(SerialRig& rig) {
    // GIVEN nobody reading WHEN more is written than the link can hold
    CHECK(rig.open());
    const std::vector<uint8_t> data = pattern(rig.overflowBytes(), 3);
    size_t first = 0;
    CHECK(rig.a().write(common::ConstByteSpan(data.data(), data.size()), first) == Status::kOk);
    CHECK(first > 0);
    CHECK(first < data.size());
    // A second write may find a little room or none; its status must match its count.
    size_t second = 0;
    const Status s = rig.a().write(common::ConstByteSpan(data.data() + first, data.size() - first), second);
    CHECK((s == Status::kOk && second > 0) || (s == Status::kWouldBlock && second == 0));
    // THEN exactly the bytes reported as written arrive: no more, no fewer, unchanged
    const size_t accepted = first + second;
    std::vector<uint8_t> expect(data.begin(), data.begin() + static_cast<std::ptrdiff_t>(accepted));
    std::vector<uint8_t> got;
    uint8_t chunk[4096];
    uint32_t idle = 0;
    while (got.size() < accepted) {
        size_t n = 0;
        (void)rig.b().read(common::ByteSpan(chunk), n);
        got.insert(got.end(), chunk, chunk + n);
        if (n == 0) CHECK_TEXT(rig.wait() && ++idle < kMaxIdlePasses, "accepted bytes never arrived");
    }
    CHECK(got == expect);
    size_t n = 0;
    CHECK(rig.b().read(common::ByteSpan(chunk), n) == Status::kWouldBlock);
}

}  // namespace hal::test
