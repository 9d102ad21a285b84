// SPDX-License-Identifier: MIT
#include "hal/test/UdpContract.hpp"

#include <cstdint>

#include "common/Status.hpp"

#include "CppUTest/TestHarness.h"

namespace hal::test {

using common::Status;

namespace {
Status receiveWhenReady(UdpRig& rig, UdpSocket& s, uint8_t* buf, size_t cap, size_t& n) {
    CHECK_TEXT(rig.waitForDatagram(s), "no datagram arrived");
    return s.receive(common::ByteSpan(buf, cap), n);
}
}  // namespace

void udpNothingWaitingIsWouldBlockWithZero(UdpRig& rig) {
    CHECK(rig.open());
    uint8_t buf[32];
    size_t n = 77;
    CHECK(rig.server().receive(common::ByteSpan(buf), n) == Status::kWouldBlock);
    LONGS_EQUAL(0, n);
    n = 77;
    CHECK(rig.client().receive(common::ByteSpan(buf), n) == Status::kWouldBlock);
    LONGS_EQUAL(0, n);
}

void udpBoundSendBeforeAnyPeerIsWouldBlock(UdpRig& rig) {
    CHECK(rig.open());
    const uint8_t msg[] = {1, 2, 3};
    CHECK(rig.server().send(common::ConstByteSpan(msg, sizeof msg)) == Status::kWouldBlock);
}

void udpDatagramsKeepTheirBoundaries(UdpRig& rig) {
    // GIVEN two datagrams sent back to back, one a full-size MAVLink v2 frame
    CHECK(rig.open());
    uint8_t big[280];
    for (size_t i = 0; i < sizeof big; ++i) big[i] = static_cast<uint8_t>(i ^ 0xA5);
    const uint8_t small[] = {0xFD, 9};
    CHECK(rig.client().send(common::ConstByteSpan(big, sizeof big)) == Status::kOk);
    CHECK(rig.client().send(common::ConstByteSpan(small, sizeof small)) == Status::kOk);
    // THEN they are received as two, in order, each whole
    uint8_t buf[512];
    size_t n = 0;
    CHECK(receiveWhenReady(rig, rig.server(), buf, sizeof buf, n) == Status::kOk);
    LONGS_EQUAL(sizeof big, n);
    MEMCMP_EQUAL(big, buf, sizeof big);
    CHECK(receiveWhenReady(rig, rig.server(), buf, sizeof buf, n) == Status::kOk);
    LONGS_EQUAL(sizeof small, n);
    MEMCMP_EQUAL(small, buf, sizeof small);
}

void udpBoundEndRepliesToTheSender(UdpRig& rig) {
    // GIVEN the client has spoken WHEN the bound end sends THEN the client hears it
    CHECK(rig.open());
    const uint8_t hello[] = {'h', 'i'};
    const uint8_t reply[] = {'y', 'o', '!'};
    CHECK(rig.client().send(common::ConstByteSpan(hello, sizeof hello)) == Status::kOk);
    uint8_t buf[16];
    size_t n = 0;
    CHECK(receiveWhenReady(rig, rig.server(), buf, sizeof buf, n) == Status::kOk);
    CHECK(rig.server().send(common::ConstByteSpan(reply, sizeof reply)) == Status::kOk);
    CHECK(receiveWhenReady(rig, rig.client(), buf, sizeof buf, n) == Status::kOk);
    LONGS_EQUAL(sizeof reply, n);
    MEMCMP_EQUAL(reply, buf, sizeof reply);
}

}  // namespace hal::test
