// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "hal/SerialPort.hpp"
#include "hal/UdpSocket.hpp"

namespace fw {

// Presents a UDP endpoint as the byte stream the MAVLink parser reads, so the App has one link
// type. Each write() becomes one datagram (the MAVLink layer writes whole frames); received
// datagrams are handed out in order, a datagram larger than the reader's span over several reads.
class DatagramStream final : public hal::SerialPort {
public:
    static constexpr size_t kMaxDatagramBytes = 2048;

    explicit DatagramStream(hal::UdpSocket& socket) noexcept : m_socket(socket) {}

    common::Status read(common::ByteSpan dst, size_t& n) noexcept override {
        n = 0;
        if (m_pos == m_len) {
            size_t got = 0;
            const common::Status s = m_socket.receive(common::ByteSpan(m_buf), got);
            if (s != common::Status::kOk) return s;
            m_len = got;
            m_pos = 0;
        }
        const size_t left = m_len - m_pos;
        n = left < dst.size() ? left : dst.size();
        std::memcpy(dst.data(), m_buf + m_pos, n);
        m_pos += n;
        return n > 0 ? common::Status::kOk : common::Status::kWouldBlock;
    }

    common::Status write(common::ConstByteSpan src, size_t& n) noexcept override {
        n = 0;
        const common::Status s = m_socket.send(src);
        if (s == common::Status::kOk) n = src.size();
        return s;
    }

private:
    hal::UdpSocket& m_socket;
    uint8_t m_buf[kMaxDatagramBytes]{};
    size_t m_len = 0;
    size_t m_pos = 0;
};

}  // namespace fw
