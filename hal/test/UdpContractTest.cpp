// SPDX-License-Identifier: MIT
// The UdpSocket contract against a UdpLink client and bound pair on loopback, ephemeral ports.
#include <poll.h>

#include "hal/linux/UdpLink.hpp"
#include "hal/test/UdpContract.hpp"

#include "CppUTest/TestHarness.h"

namespace {

class UdpLinkRig final : public hal::test::UdpRig {
public:
    bool open() override {
        return m_server.openBound(0, "127.0.0.1") == common::Status::kOk &&
               m_client.openClient("127.0.0.1", m_server.localPort()) == common::Status::kOk;
    }
    hal::UdpSocket& client() override { return m_client; }
    hal::UdpSocket& server() override { return m_server; }
    bool waitForDatagram(hal::UdpSocket& endpoint) override {
        const hal::linux::UdpLink& link = &endpoint == &m_client ? m_client : m_server;
        pollfd p{link.nativeHandle(), POLLIN, 0};
        return ::poll(&p, 1, 5000) > 0;
    }

private:
    hal::linux::UdpLink m_server;
    hal::linux::UdpLink m_client;
};

}  // namespace

TEST_GROUP(UdpContract_UdpLink) {
    UdpLinkRig rig;
};
KESTREL_UDP_CONTRACT(UdpContract_UdpLink)
