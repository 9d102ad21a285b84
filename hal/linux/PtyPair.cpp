// SPDX-License-Identifier: MIT
#include "hal/linux/PtyPair.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>

#include "hal/linux/ErrorText.hpp"

namespace hal::linux {

using common::Status;

Status PtyPair::open(uint32_t baud) noexcept {
    close();
    if (!TermiosSerial::isSupportedBaud(baud)) {
        formatMessage(m_error, "pty", "", "unsupported baud");
        return Status::kInvalid;
    }
    const int master_fd = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (master_fd < 0) {
        formatError(m_error, "posix_openpt", "/dev/ptmx", errno);
        return Status::kIoError;
    }
    if (grantpt(master_fd) != 0 || unlockpt(master_fd) != 0 ||
        ptsname_r(master_fd, m_slavePath, sizeof m_slavePath) != 0) {
        formatError(m_error, "unlockpt", "/dev/ptmx", errno);
        ::close(master_fd);
        m_slavePath[0] = '\0';
        return Status::kIoError;
    }
    // The slave is configured first: its termios is the pair's line discipline, and raw mode
    // there is what stops the kernel echoing or translating bytes written into the master.
    Status s = m_slave.open(m_slavePath, baud);
    if (s != Status::kOk) {
        std::snprintf(m_error, sizeof m_error, "%s", m_slave.lastError());
        ::close(master_fd);
        return s;
    }
    s = m_master.adopt(master_fd, baud, "/dev/ptmx");
    if (s != Status::kOk) {
        std::snprintf(m_error, sizeof m_error, "%s", m_master.lastError());
        m_slave.close();
        return s;
    }
    m_error[0] = '\0';
    return Status::kOk;
}

void PtyPair::close() noexcept {
    m_slave.close();
    m_master.close();
}

}  // namespace hal::linux
