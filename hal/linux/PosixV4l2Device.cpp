// SPDX-License-Identifier: MIT
#include "hal/linux/PosixV4l2Device.hpp"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>

namespace hal::linux {

int PosixV4l2Device::open(const char* path) noexcept {
    close();
    const int fd = ::open(path, O_RDWR | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return -errno;
    m_fd = fd;
    return 0;
}

void PosixV4l2Device::close() noexcept {
    if (m_fd >= 0) ::close(m_fd);
    m_fd = -1;
}

int PosixV4l2Device::ioctl(unsigned long request, void* arg) noexcept {
    if (m_fd < 0) return -EBADF;
    for (int attempt = 0; attempt < 4; ++attempt) {  // a signal may cut any ioctl short
        if (::ioctl(m_fd, request, arg) == 0) return 0;
        if (errno != EINTR) return -errno;
    }
    return -EINTR;
}

void* PosixV4l2Device::map(size_t length, off_t offset) noexcept {
    if (m_fd < 0) return nullptr;
    void* p = ::mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_SHARED, m_fd, offset);
    return p == MAP_FAILED ? nullptr : p;
}

void PosixV4l2Device::unmap(void* addr, size_t length) noexcept {
    if (addr != nullptr) ::munmap(addr, length);
}

}  // namespace hal::linux
