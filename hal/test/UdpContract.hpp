// SPDX-License-Identifier: MIT
#pragma once
#include "hal/UdpSocket.hpp"

namespace hal::test {

// A client endpoint and a bound endpoint the client sends to.
class UdpRig {
public:
    virtual bool open() = 0;
    virtual UdpSocket& client() = 0;
    virtual UdpSocket& server() = 0;
    // Blocks (bounded) until the endpoint has a datagram; false after a generous deadline.
    virtual bool waitForDatagram(UdpSocket& endpoint) = 0;

protected:
    ~UdpRig() = default;
};

void udpNothingWaitingIsWouldBlockWithZero(UdpRig& rig);
void udpBoundSendBeforeAnyPeerIsWouldBlock(UdpRig& rig);
void udpDatagramsKeepTheirBoundaries(UdpRig& rig);
void udpBoundEndRepliesToTheSender(UdpRig& rig);

}  // namespace hal::test

#define KESTREL_UDP_CONTRACT(group)                                                                        \
    TEST(group, NothingWaitingIsWouldBlockWithZero) { hal::test::udpNothingWaitingIsWouldBlockWithZero(rig); } \
    TEST(group, BoundSendBeforeAnyPeerIsWouldBlock) { hal::test::udpBoundSendBeforeAnyPeerIsWouldBlock(rig); } \
    TEST(group, DatagramsKeepTheirBoundaries) { hal::test::udpDatagramsKeepTheirBoundaries(rig); }          \
    TEST(group, BoundEndRepliesToTheSender) { hal::test::udpBoundEndRepliesToTheSender(rig); }
