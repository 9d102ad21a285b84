// SPDX-License-Identifier: MIT
#include "hal/linux/UdpLink.hpp"

#include <arpa/inet.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>

#include "hal/linux/ErrorText.hpp"

namespace hal::linux {

using common::Status;

namespace {

bool parseIpv4(const char* host, uint16_t port, sockaddr_in& out) noexcept {
    out = sockaddr_in{};
    out.sin_family = AF_INET;
    out.sin_port = htons(port);
    return host != nullptr && inet_pton(AF_INET, host, &out.sin_addr) == 1;
}

const sockaddr* asSockaddr(const sockaddr_in& a) noexcept { return reinterpret_cast<const sockaddr*>(&a); }

}  // namespace

Status UdpLink::fail(const char* what, int err, Status s) noexcept {
    ++m_counters.errors;
    formatError(m_error, what, "udp", err);
    return s;
}

Status UdpLink::openSocket(const char* what) noexcept {
    close();
    m_fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (m_fd < 0) return fail(what, errno, Status::kIoError);
    return Status::kOk;
}

Status UdpLink::openClient(const char* host, uint16_t port) noexcept {
    sockaddr_in peer{};
    if (port == 0 || !parseIpv4(host, port, peer)) {
        formatMessage(m_error, "client", host, "not a dotted IPv4 address and non-zero port");
        return Status::kInvalid;
    }
    Status s = openSocket("socket");
    if (s != Status::kOk) return s;
    // connect() on UDP only fixes the peer: the kernel then drops datagrams from anyone else and
    // reports the peer's ICMP "port unreachable" to us as ECONNREFUSED.
    if (::connect(m_fd, asSockaddr(peer), sizeof peer) != 0) {
        s = fail("connect", errno, Status::kIoError);
        close();
        return s;
    }
    m_peer = peer;
    m_connected = true;
    m_hasPeer = true;
    m_error[0] = '\0';
    return Status::kOk;
}

Status UdpLink::openBound(uint16_t port, const char* bind_host) noexcept {
    sockaddr_in local{};
    if (!parseIpv4(bind_host, port, local)) {
        formatMessage(m_error, "bind", bind_host, "not a dotted IPv4 address");
        return Status::kInvalid;
    }
    Status s = openSocket("socket");
    if (s != Status::kOk) return s;
    if (::bind(m_fd, asSockaddr(local), sizeof local) != 0) {
        const int err = errno;
        s = fail("bind", err, err == EADDRINUSE || err == EACCES ? Status::kInvalid : Status::kIoError);
        close();
        return s;
    }
    m_error[0] = '\0';
    return Status::kOk;
}

void UdpLink::close() noexcept {
    if (m_fd >= 0) ::close(m_fd);
    m_fd = -1;
    m_connected = false;
    m_hasPeer = false;
    m_peer = sockaddr_in{};
}

uint16_t UdpLink::localPort() const noexcept {
    sockaddr_in local{};
    socklen_t len = sizeof local;
    if (m_fd < 0 || ::getsockname(m_fd, reinterpret_cast<sockaddr*>(&local), &len) != 0) return 0;
    return ntohs(local.sin_port);
}

Status UdpLink::send(common::ConstByteSpan datagram) noexcept {
    if (m_fd < 0) return Status::kNotOpen;
    if (datagram.empty()) return Status::kInvalid;
    if (!m_hasPeer) return Status::kWouldBlock;
    const ssize_t put = m_connected
                            ? ::send(m_fd, datagram.data(), datagram.size(), MSG_NOSIGNAL)
                            : ::sendto(m_fd, datagram.data(), datagram.size(), MSG_NOSIGNAL,
                                       asSockaddr(m_peer), sizeof m_peer);
    if (put >= 0) {
        ++m_counters.datagrams_out;
        m_counters.bytes_out += static_cast<uint64_t>(put);
        return Status::kOk;
    }
    const int err = errno;
    if (err == EAGAIN || err == EWOULDBLOCK || err == ENOBUFS) return Status::kWouldBlock;
    if (err == ECONNREFUSED) {
        ++m_counters.refused;
        return fail("send", err, Status::kIoError);
    }
    return fail("send", err, err == EMSGSIZE ? Status::kInvalid : Status::kIoError);
}

Status UdpLink::receive(common::ByteSpan dst, size_t& n) noexcept {
    n = 0;
    if (m_fd < 0) return Status::kNotOpen;
    sockaddr_in from{};
    socklen_t from_len = sizeof from;
    // MSG_TRUNC makes the kernel return the datagram's real length, so truncation is visible.
    const ssize_t got = ::recvfrom(m_fd, dst.data(), dst.size(), MSG_TRUNC,
                                   reinterpret_cast<sockaddr*>(&from), &from_len);
    if (got < 0) {
        const int err = errno;
        if (err == EAGAIN || err == EWOULDBLOCK || err == EINTR) return Status::kWouldBlock;
        if (err == ECONNREFUSED) {  // an earlier send bounced; nothing to read
            ++m_counters.refused;
            return Status::kWouldBlock;
        }
        return fail("recv", err, Status::kIoError);
    }
    if (!m_connected) {
        m_peer = from;
        m_hasPeer = true;
    }
    ++m_counters.datagrams_in;
    const size_t len = static_cast<size_t>(got);
    n = len < dst.size() ? len : dst.size();
    m_counters.bytes_in += n;
    if (len > dst.size()) {
        ++m_counters.truncated;
        return Status::kInvalid;
    }
    return Status::kOk;
}

}  // namespace hal::linux
