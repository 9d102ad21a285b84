// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Status.hpp"
#include "hal/SerialPort.hpp"

namespace hal::linux {

// A UART (or pty) through termios: raw 8N1, no flow control, non-blocking. The Pixhawk's TELEM2
// runs at 921600 by default for a companion computer, so the table covers the Linux high rates.
class TermiosSerial final : public SerialPort {
public:
    struct Counters {
        uint64_t bytes_in = 0;
        uint64_t bytes_out = 0;
        uint32_t errors = 0;  // failed reads/writes (not EAGAIN)
    };

    TermiosSerial() noexcept = default;
    ~TermiosSerial() noexcept { close(); }
    TermiosSerial(const TermiosSerial&) = delete;
    TermiosSerial& operator=(const TermiosSerial&) = delete;

    // kOk; kInvalid for a baud not in the table or a path that is not a tty; kNotOpen when the
    // device does not exist; kUnsupported when the UART driver did not take the rate; kIoError
    // for other failures (permission, busy). lastError() says why.
    [[nodiscard]] common::Status open(const char* path, uint32_t baud) noexcept;
    // Takes ownership of an already open descriptor (a pty master) and configures it the same way.
    // On failure the descriptor is closed.
    [[nodiscard]] common::Status adopt(int fd, uint32_t baud, const char* name) noexcept;
    void close() noexcept;

    common::Status read(common::ByteSpan dst, size_t& n) noexcept override;
    common::Status write(common::ConstByteSpan src, size_t& n) noexcept override;

    bool isOpen() const noexcept { return m_fd >= 0; }
    int nativeHandle() const noexcept { return m_fd; }
    uint32_t baud() const noexcept { return m_baud; }
    const Counters& counters() const noexcept { return m_counters; }
    // Human-readable reason for the last failure ("" when none), e.g.
    // "open /dev/ttyAMA0: No such file or directory".
    const char* lastError() const noexcept { return m_error; }

    static bool isSupportedBaud(uint32_t baud) noexcept;

private:
    common::Status configure(uint32_t baud) noexcept;
    common::Status failIo(const char* what, int err) noexcept;
    bool hungUp() const noexcept;

    int m_fd = -1;
    uint32_t m_baud = 0;
    Counters m_counters;
    char m_path[64] = "";
    char m_error[160] = "";
};

}  // namespace hal::linux
