// SPDX-License-Identifier: MIT
#pragma once
#include <netinet/in.h>

#include <cstddef>
#include <cstdint>

#include "common/Status.hpp"
#include "hal/UdpSocket.hpp"

namespace hal::linux {

// Non-blocking IPv4 datagram endpoint in one of two modes:
//  - client ("udpout"): connected to host:port, hears only that peer;
//  - bound ("udpin"): listens on a port and replies to whoever sent the last datagram, which is
//    how an offboard program sits on PX4 SITL's 14540 while PX4 sends from 14580.
class UdpLink final : public UdpSocket {
public:
    struct Counters {
        uint32_t datagrams_in = 0;
        uint32_t datagrams_out = 0;
        uint64_t bytes_in = 0;
        uint64_t bytes_out = 0;
        uint32_t truncated = 0;  // datagrams larger than the caller's buffer (tail lost)
        uint32_t refused = 0;    // ICMP port unreachable from the peer
        uint32_t errors = 0;
    };

    UdpLink() noexcept = default;
    ~UdpLink() noexcept { close(); }
    UdpLink(const UdpLink&) = delete;
    UdpLink& operator=(const UdpLink&) = delete;

    // host is a dotted IPv4 address ("127.0.0.1"); no name lookup, which could block.
    [[nodiscard]] common::Status openClient(const char* host, uint16_t port) noexcept;
    // port 0 picks an ephemeral port (see localPort()). bind_host defaults to all interfaces.
    [[nodiscard]] common::Status openBound(uint16_t port, const char* bind_host = "0.0.0.0") noexcept;
    void close() noexcept;

    // kOk; kWouldBlock when no peer is known yet or the socket buffer is full; kInvalid for an
    // empty or oversized datagram; kIoError when the peer refused the previous datagram.
    common::Status send(common::ConstByteSpan datagram) noexcept override;
    // kOk with one whole datagram; kWouldBlock with n == 0 when none waits; kInvalid when the
    // datagram was longer than dst (n == dst.size(), the tail is gone).
    common::Status receive(common::ByteSpan dst, size_t& n) noexcept override;

    bool isOpen() const noexcept { return m_fd >= 0; }
    int nativeHandle() const noexcept { return m_fd; }
    bool hasPeer() const noexcept { return m_hasPeer; }
    uint16_t localPort() const noexcept;
    uint16_t peerPort() const noexcept { return m_hasPeer ? ntohs(m_peer.sin_port) : uint16_t{0}; }
    const Counters& counters() const noexcept { return m_counters; }
    const char* lastError() const noexcept { return m_error; }

private:
    common::Status openSocket(const char* what) noexcept;
    common::Status fail(const char* what, int err, common::Status s) noexcept;

    int m_fd = -1;
    bool m_connected = false;
    bool m_hasPeer = false;
    sockaddr_in m_peer{};
    Counters m_counters;
    char m_error[160] = "";
};

}  // namespace hal::linux
