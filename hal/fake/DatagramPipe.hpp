// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "hal/UdpSocket.hpp"

namespace hal::fake {

// One-way in-memory datagram queue with both ends as UdpSockets: what one end sends, the other
// receives, datagram by datagram. Fixed capacity; a full queue refuses (kFull, counted).
template <size_t kDepth = 8, size_t kMaxBytes = 1024>
class DatagramPipe {
public:
    class End final : public UdpSocket {
    public:
        explicit End(DatagramPipe& pipe) noexcept : m_pipe(pipe) {}
        common::Status send(common::ConstByteSpan d) noexcept override { return m_pipe.push(d); }
        common::Status receive(common::ByteSpan dst, size_t& n) noexcept override { return m_pipe.pop(dst, n); }

    private:
        DatagramPipe& m_pipe;
    };

    End& sender() noexcept { return m_sender; }
    End& receiver() noexcept { return m_receiver; }
    uint32_t refused() const noexcept { return m_refused; }
    size_t queued() const noexcept { return m_count; }

private:
    common::Status push(common::ConstByteSpan d) noexcept {
        if (m_count == kDepth || d.size() > kMaxBytes) {
            ++m_refused;
            return common::Status::kFull;
        }
        Slot& s = m_slots[(m_head + m_count) % kDepth];
        std::memcpy(s.bytes, d.data(), d.size());
        s.len = d.size();
        ++m_count;
        return common::Status::kOk;
    }
    common::Status pop(common::ByteSpan dst, size_t& n) noexcept {
        n = 0;
        if (m_count == 0) return common::Status::kWouldBlock;
        const Slot& s = m_slots[m_head];
        n = s.len < dst.size() ? s.len : dst.size();  // like UDP: a short buffer truncates
        std::memcpy(dst.data(), s.bytes, n);
        m_head = (m_head + 1) % kDepth;
        --m_count;
        return common::Status::kOk;
    }

    struct Slot {
        uint8_t bytes[kMaxBytes];
        size_t len;
    };
    Slot m_slots[kDepth]{};
    size_t m_head = 0;
    size_t m_count = 0;
    uint32_t m_refused = 0;
    End m_sender{*this};
    End m_receiver{*this};
};

}  // namespace hal::fake
