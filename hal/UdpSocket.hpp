// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>

#include "common/Span.hpp"
#include "common/Status.hpp"

namespace hal {

// A non-blocking datagram endpoint. A client socket sends to its configured peer; a bound
// socket replies to whoever sent it the last datagram (how PX4 SITL's offboard port behaves).
// send() before any peer is known returns kWouldBlock.
class UdpSocket {
public:
    [[nodiscard]] virtual common::Status send(common::ConstByteSpan datagram) noexcept = 0;
    [[nodiscard]] virtual common::Status receive(common::ByteSpan dst, size_t& n) noexcept = 0;

protected:
    ~UdpSocket() = default;
};

}  // namespace hal
