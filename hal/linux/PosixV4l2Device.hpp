// SPDX-License-Identifier: MIT
#pragma once
#include "hal/linux/V4l2Device.hpp"

namespace hal::linux {

// The real /dev/videoN: open/ioctl/mmap straight to the kernel, EINTR retried.
class PosixV4l2Device final : public V4l2Device {
public:
    PosixV4l2Device() noexcept = default;
    ~PosixV4l2Device() noexcept { close(); }
    PosixV4l2Device(const PosixV4l2Device&) = delete;
    PosixV4l2Device& operator=(const PosixV4l2Device&) = delete;

    int open(const char* path) noexcept override;
    void close() noexcept override;
    int ioctl(unsigned long request, void* arg) noexcept override;
    void* map(size_t length, off_t offset) noexcept override;
    void unmap(void* addr, size_t length) noexcept override;

private:
    int m_fd = -1;
};

}  // namespace hal::linux
