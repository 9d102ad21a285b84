// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "common/Status.hpp"
#include "hal/linux/TermiosSerial.hpp"

namespace hal::linux {

// A pseudo-terminal pair: two TermiosSerial ends joined by the kernel's tty layer, so tests and
// the simulator exercise the real termios path (raw mode, non-blocking I/O, hangup) without a
// UART. The slave path (/dev/pts/N) can be handed to another program instead of slave().
// Both ends are kept open: a pty master whose slave is closed reads EIO (a hangup).
class PtyPair final {
public:
    [[nodiscard]] common::Status open(uint32_t baud) noexcept;
    void close() noexcept;

    TermiosSerial& master() noexcept { return m_master; }
    TermiosSerial& slave() noexcept { return m_slave; }
    const char* slavePath() const noexcept { return m_slavePath; }
    const char* lastError() const noexcept { return m_error; }

private:
    TermiosSerial m_master;
    TermiosSerial m_slave;
    char m_slavePath[64] = "";
    char m_error[160] = "";
};

}  // namespace hal::linux
