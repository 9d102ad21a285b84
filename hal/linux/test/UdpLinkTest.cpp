// SPDX-License-Identifier: MIT
// UdpLink modes on 127.0.0.1 with ephemeral ports; the datagram contract lives in hal/test.
#include <poll.h>

#include <cstring>

#include "hal/linux/UdpLink.hpp"

#include "CppUTest/TestHarness.h"

using common::Status;
using hal::linux::UdpLink;

namespace {
bool waitReadable(const UdpLink& link) {
    pollfd p{link.nativeHandle(), POLLIN, 0};
    return ::poll(&p, 1, 5000) > 0;
}
Status sendText(UdpLink& link, const char* text) {
    return link.send(common::ConstByteSpan(reinterpret_cast<const uint8_t*>(text), std::strlen(text)));
}
}  // namespace

TEST_GROUP(UdpLink) {
    UdpLink server;
    UdpLink alice;
    UdpLink bob;
    uint8_t buf[64] = {};
    size_t n = 0;

    void openServerAndClient(UdpLink& client) {
        CHECK(server.openBound(0, "127.0.0.1") == Status::kOk);
        CHECK(server.localPort() != 0);
        CHECK(client.openClient("127.0.0.1", server.localPort()) == Status::kOk);
    }
    Status receiveOn(UdpLink& link) {
        CHECK(waitReadable(link));
        return link.receive(common::ByteSpan(buf), n);
    }
};

TEST(UdpLink, BadAddressesAreInvalid) {
    CHECK(alice.openClient("localhost", 14540) == Status::kInvalid);  // no name lookup
    CHECK(alice.openClient("127.0.0.1", 0) == Status::kInvalid);
    CHECK(server.openBound(14540, "not-an-ip") == Status::kInvalid);
    CHECK(std::strlen(alice.lastError()) > 0);
}

TEST(UdpLink, ClosedLinkIsNotOpen) {
    CHECK(sendText(alice, "x") == Status::kNotOpen);
    CHECK(alice.receive(common::ByteSpan(buf), n) == Status::kNotOpen);
}

TEST(UdpLink, PortInUseIsInvalidWithTheReason) {
    CHECK(server.openBound(0, "127.0.0.1") == Status::kOk);
    CHECK(bob.openBound(server.localPort(), "127.0.0.1") == Status::kInvalid);
    CHECK(std::strstr(bob.lastError(), "in use") != nullptr);
}

TEST(UdpLink, BoundLinkRepliesToWhoeverSpokeLast) {
    // GIVEN a bound link and two clients
    openServerAndClient(alice);
    CHECK(bob.openClient("127.0.0.1", server.localPort()) == Status::kOk);
    // WHEN alice speaks THEN the reply goes to alice
    CHECK(sendText(alice, "a") == Status::kOk);
    CHECK(receiveOn(server) == Status::kOk);
    LONGS_EQUAL(alice.localPort(), server.peerPort());
    CHECK(sendText(server, "to-a") == Status::kOk);
    CHECK(receiveOn(alice) == Status::kOk);
    MEMCMP_EQUAL("to-a", buf, 4);
    // WHEN bob speaks next THEN replies follow bob, and alice hears nothing more
    CHECK(sendText(bob, "b") == Status::kOk);
    CHECK(receiveOn(server) == Status::kOk);
    LONGS_EQUAL(bob.localPort(), server.peerPort());
    CHECK(sendText(server, "to-b") == Status::kOk);
    CHECK(receiveOn(bob) == Status::kOk);
    MEMCMP_EQUAL("to-b", buf, 4);
    CHECK(alice.receive(common::ByteSpan(buf), n) == Status::kWouldBlock);
}

TEST(UdpLink, ClientHearsOnlyItsPeer) {
    // GIVEN alice connected to the server, and bob bound elsewhere sending to alice's port
    openServerAndClient(alice);
    CHECK(bob.openBound(0, "127.0.0.1") == Status::kOk);
    UdpLink stranger;
    CHECK(stranger.openClient("127.0.0.1", alice.localPort()) == Status::kOk);
    CHECK(sendText(stranger, "spoof") == Status::kOk);
    // WHEN the real peer then speaks THEN alice receives only the peer's datagram
    CHECK(sendText(alice, "hi") == Status::kOk);
    CHECK(receiveOn(server) == Status::kOk);
    CHECK(sendText(server, "peer") == Status::kOk);
    CHECK(receiveOn(alice) == Status::kOk);
    MEMCMP_EQUAL("peer", buf, 4);
    CHECK(alice.receive(common::ByteSpan(buf), n) == Status::kWouldBlock);
}

TEST(UdpLink, OversizedDatagramIsInvalidAndCounted) {
    openServerAndClient(alice);
    uint8_t big[100];
    for (size_t i = 0; i < sizeof big; ++i) big[i] = static_cast<uint8_t>(i);
    CHECK(alice.send(common::ConstByteSpan(big, sizeof big)) == Status::kOk);
    CHECK(receiveOn(server) == Status::kInvalid);
    LONGS_EQUAL(sizeof buf, n);
    MEMCMP_EQUAL(big, buf, sizeof buf);
    LONGS_EQUAL(1, server.counters().truncated);
}

TEST(UdpLink, PeerThatIsNotListeningIsReportedNotFatal) {
    // GIVEN a client aimed at a port nobody listens on (bound then closed to learn a free port)
    CHECK(server.openBound(0, "127.0.0.1") == Status::kOk);
    const uint16_t port = server.localPort();
    server.close();
    CHECK(alice.openClient("127.0.0.1", port) == Status::kOk);
    // WHEN it sends and the ICMP refusal comes back
    CHECK(sendText(alice, "anyone?") == Status::kOk);
    pollfd p{alice.nativeHandle(), POLLIN, 0};
    CHECK(::poll(&p, 1, 5000) > 0);  // the socket error wakes poll as POLLERR
    // THEN receive() reports nothing to read, counts the refusal, and the link stays usable
    CHECK(alice.receive(common::ByteSpan(buf), n) == Status::kWouldBlock);
    LONGS_EQUAL(1, alice.counters().refused);
    CHECK(alice.isOpen());
}
