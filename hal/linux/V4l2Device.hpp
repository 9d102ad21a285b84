// SPDX-License-Identifier: MIT
#pragma once
#include <sys/types.h>

#include <cstddef>

namespace hal::linux {

// Every system call the V4L2 camera makes, behind one seam: PosixV4l2Device forwards to the
// kernel, and the tests' FakeV4l2Device plays a driver (format offers, size adjustment, buffer
// queues, errors mid-stream) without /dev/video*. Calls return 0 or a negative errno, never set
// errno, so a fake can be exact about which error it reports. One device per object.
class V4l2Device {
public:
    // Opens the node non-blocking (so VIDIOC_DQBUF answers EAGAIN instead of waiting).
    virtual int open(const char* path) noexcept = 0;
    virtual void close() noexcept = 0;
    virtual int ioctl(unsigned long request, void* arg) noexcept = 0;
    // Maps one driver buffer (length and offset from VIDIOC_QUERYBUF); nullptr on failure.
    virtual void* map(size_t length, off_t offset) noexcept = 0;
    virtual void unmap(void* addr, size_t length) noexcept = 0;

protected:
    ~V4l2Device() = default;
};

}  // namespace hal::linux
