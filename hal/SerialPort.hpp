// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>

#include "common/Span.hpp"
#include "common/Status.hpp"

namespace hal {

// A non-blocking byte stream (the Pixhawk's TELEM2 UART, a pty, an in-memory pipe).
// read() returns kOk with n > 0, kWouldBlock with n == 0 when nothing is waiting, or an error.
// write() may accept fewer bytes than offered (n tells how many); the caller keeps the rest.
class SerialPort {
public:
    [[nodiscard]] virtual common::Status read(common::ByteSpan dst, size_t& n) noexcept = 0;
    [[nodiscard]] virtual common::Status write(common::ConstByteSpan src, size_t& n) noexcept = 0;

protected:
    ~SerialPort() = default;
};

}  // namespace hal
