// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Ring.hpp"
#include "hal/SerialPort.hpp"

namespace hal::fake {

// One direction of an in-memory byte stream with a fixed capacity. A full pipe accepts only
// what fits (a partial write, like a UART's TX buffer) and counts the refused bytes.
template <size_t kCapacity>
class ByteQueue {
public:
    size_t write(common::ConstByteSpan src) noexcept {
        size_t n = 0;
        while (n < src.size() && m_ring.push(src[n]) == common::Status::kOk) ++n;
        m_refused += static_cast<uint32_t>(src.size() - n);
        return n;
    }
    size_t read(common::ByteSpan dst) noexcept {
        size_t n = 0;
        uint8_t b = 0;
        while (n < dst.size() && m_ring.pop(b) == common::Status::kOk) dst[n++] = b;
        return n;
    }
    size_t size() const noexcept { return m_ring.size(); }
    uint32_t refusedBytes() const noexcept { return m_refused; }

private:
    common::Ring<uint8_t, kCapacity> m_ring;
    uint32_t m_refused = 0;
};

// Both ends of a full-duplex in-memory serial link: endA() and endB() are SerialPorts that see
// each other's writes. Used by tests and by the simulator's lockstep link.
template <size_t kCapacity = 8192>
class BytePipe {
public:
    class End final : public SerialPort {
    public:
        End(ByteQueue<kCapacity>& rx, ByteQueue<kCapacity>& tx) noexcept : m_rx(rx), m_tx(tx) {}
        common::Status read(common::ByteSpan dst, size_t& n) noexcept override {
            n = m_rx.read(dst);
            return n > 0 ? common::Status::kOk : common::Status::kWouldBlock;
        }
        common::Status write(common::ConstByteSpan src, size_t& n) noexcept override {
            n = m_tx.write(src);
            return (n == 0 && !src.empty()) ? common::Status::kWouldBlock : common::Status::kOk;
        }

    private:
        ByteQueue<kCapacity>& m_rx;
        ByteQueue<kCapacity>& m_tx;
    };

    End& endA() noexcept { return m_a; }
    End& endB() noexcept { return m_b; }
    const ByteQueue<kCapacity>& towardA() const noexcept { return m_toA; }
    const ByteQueue<kCapacity>& towardB() const noexcept { return m_toB; }

private:
    ByteQueue<kCapacity> m_toA;
    ByteQueue<kCapacity> m_toB;
    End m_a{m_toA, m_toB};
    End m_b{m_toB, m_toA};
};

}  // namespace hal::fake
