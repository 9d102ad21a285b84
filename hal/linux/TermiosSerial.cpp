// SPDX-License-Identifier: MIT
#include "hal/linux/TermiosSerial.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>

#include "hal/linux/ErrorText.hpp"

namespace hal::linux {

using common::Status;

namespace {

struct BaudEntry {
    uint32_t baud;
    speed_t code;
};

// Only rates every Linux UART driver accepts as a Bnnn code; anything else would need BOTHER and
// is refused rather than silently rounded.
constexpr BaudEntry kBaudTable[] = {
    {9600, B9600},       {19200, B19200},     {38400, B38400},     {57600, B57600},
    {115200, B115200},   {230400, B230400},   {460800, B460800},   {500000, B500000},
    {576000, B576000},   {921600, B921600},   {1000000, B1000000}, {1500000, B1500000},
    {2000000, B2000000},
};

bool lookupBaud(uint32_t baud, speed_t& code) noexcept {
    for (const BaudEntry& e : kBaudTable) {
        if (e.baud == baud) {
            code = e.code;
            return true;
        }
    }
    return false;
}

// A missing device (unplugged USB adapter, wrong path) is a configuration problem the operator can
// fix; it gets its own status so the caller can say "no such port" instead of "I/O error".
Status openErrorStatus(int err) noexcept {
    switch (err) {
        case ENOENT:
        case ENODEV:
        case ENXIO: return Status::kNotOpen;
        case ENOTTY: return Status::kInvalid;
        default: return Status::kIoError;
    }
}

// Unix98 pty slaves (majors 136..143) and the multiplexer /dev/ptmx (5:2): no line, no rate.
bool isPty(int fd) noexcept {
    struct stat st {};
    if (fstat(fd, &st) != 0 || !S_ISCHR(st.st_mode)) return false;
    const unsigned int maj = major(st.st_rdev);
    return (maj >= 136 && maj <= 143) || (maj == 5 && minor(st.st_rdev) == 2);
}

// tcsetattr() succeeds if any one change took, and a UART driver that cannot make a rate may
// store the nearest one it can, so the rate is read back. A pty keeps whatever it is told, but
// emulators (qemu-user) may not carry the high rates through, so ptys are not checked.
bool speedTook(int fd, speed_t code) noexcept {
    if (isPty(fd)) return true;
    termios now{};
    return tcgetattr(fd, &now) == 0 && cfgetospeed(&now) == code && cfgetispeed(&now) == code;
}

}  // namespace

bool TermiosSerial::isSupportedBaud(uint32_t baud) noexcept {
    speed_t code{};
    return lookupBaud(baud, code);
}

Status TermiosSerial::open(const char* path, uint32_t baud) noexcept {
    close();
    if (path == nullptr || path[0] == '\0') {
        formatMessage(m_error, "open", "", "empty device path");
        return Status::kInvalid;
    }
    std::snprintf(m_path, sizeof m_path, "%s", path);
    if (!isSupportedBaud(baud)) {
        char reason[48];
        std::snprintf(reason, sizeof reason, "unsupported baud %lu", static_cast<unsigned long>(baud));
        formatMessage(m_error, "open", m_path, reason);
        return Status::kInvalid;
    }
    const int fd = ::open(path, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        const int err = errno;
        formatError(m_error, "open", m_path, err);
        return openErrorStatus(err);
    }
    m_fd = fd;
    return configure(baud);
}

Status TermiosSerial::adopt(int fd, uint32_t baud, const char* name) noexcept {
    close();
    std::snprintf(m_path, sizeof m_path, "%s", name != nullptr ? name : "fd");
    if (fd < 0 || !isSupportedBaud(baud)) {
        if (fd >= 0) ::close(fd);
        formatMessage(m_error, "adopt", m_path, fd < 0 ? "bad descriptor" : "unsupported baud");
        return Status::kInvalid;
    }
    const int flags = fcntl(fd, F_GETFL);
    if (flags < 0 || fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0) {
        const int err = errno;
        ::close(fd);
        formatError(m_error, "fcntl", m_path, err);
        return Status::kIoError;
    }
    m_fd = fd;
    return configure(baud);
}

// Raw 8N1 without any flow control: MAVLink is binary, so no byte may be translated (CR/LF),
// swallowed (XON/XOFF) or wait for a line end, and TELEM2 is usually wired without RTS/CTS.
Status TermiosSerial::configure(uint32_t baud) noexcept {
    speed_t code{};
    (void)lookupBaud(baud, code);
    termios tio{};
    if (tcgetattr(m_fd, &tio) != 0) {
        const int err = errno;
        formatError(m_error, "tcgetattr", m_path, err);
        close();
        return err == ENOTTY ? Status::kInvalid : Status::kIoError;
    }
    cfmakeraw(&tio);
    tio.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
    tio.c_cflag |= CS8 | CLOCAL | CREAD;
    tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
    tio.c_cc[VMIN] = 0;
    tio.c_cc[VTIME] = 0;
    if (cfsetispeed(&tio, code) != 0 || cfsetospeed(&tio, code) != 0 ||
        tcsetattr(m_fd, TCSANOW, &tio) != 0) {
        const int err = errno;
        formatError(m_error, "tcsetattr", m_path, err);
        close();
        return Status::kIoError;
    }
    if (!speedTook(m_fd, code)) {
        char reason[64];
        std::snprintf(reason, sizeof reason, "driver did not take %lu baud", static_cast<unsigned long>(baud));
        formatMessage(m_error, "tcsetattr", m_path, reason);
        close();
        return Status::kUnsupported;
    }
    // Bytes that arrived before we owned the port belong to nobody; start from a clean line.
    (void)tcflush(m_fd, TCIOFLUSH);
    m_baud = baud;
    m_error[0] = '\0';
    return Status::kOk;
}

void TermiosSerial::close() noexcept {
    if (m_fd >= 0) ::close(m_fd);
    m_fd = -1;
    m_baud = 0;
}

Status TermiosSerial::failIo(const char* what, int err) noexcept {
    ++m_counters.errors;
    formatError(m_error, what, m_path, err);
    return Status::kIoError;
}

bool TermiosSerial::hungUp() const noexcept {
    pollfd p{m_fd, POLLIN, 0};
    return ::poll(&p, 1, 0) > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0;
}

Status TermiosSerial::read(common::ByteSpan dst, size_t& n) noexcept {
    n = 0;
    if (m_fd < 0) return Status::kNotOpen;
    if (dst.empty()) return Status::kWouldBlock;
    for (int attempt = 0; attempt < 3; ++attempt) {  // EINTR is retried, but not forever
        const ssize_t got = ::read(m_fd, dst.data(), dst.size());
        if (got > 0) {
            n = static_cast<size_t>(got);
            m_counters.bytes_in += n;
            return Status::kOk;
        }
        // With VMIN=0 a read of 0 means "nothing yet", but a hung-up tty (USB adapter pulled, pty
        // master closed) also reads 0 for ever; only poll() tells the two apart.
        if (got == 0) return hungUp() ? failIo("read", EIO) : Status::kWouldBlock;
        if (errno == EAGAIN || errno == EWOULDBLOCK) return Status::kWouldBlock;
        if (errno != EINTR) return failIo("read", errno);
    }
    return Status::kWouldBlock;
}

Status TermiosSerial::write(common::ConstByteSpan src, size_t& n) noexcept {
    n = 0;
    if (m_fd < 0) return Status::kNotOpen;
    if (src.empty()) return Status::kOk;
    for (int attempt = 0; attempt < 3; ++attempt) {
        const ssize_t put = ::write(m_fd, src.data(), src.size());
        if (put >= 0) {
            n = static_cast<size_t>(put);
            m_counters.bytes_out += n;
            return n > 0 ? Status::kOk : Status::kWouldBlock;
        }
        if (errno == EAGAIN || errno == EWOULDBLOCK) return Status::kWouldBlock;
        if (errno != EINTR) return failIo("write", errno);
    }
    return Status::kWouldBlock;
}

}  // namespace hal::linux
