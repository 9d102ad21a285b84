// SPDX-License-Identifier: MIT
// The SerialPort contract run against every byte-stream backend that works on this machine.
#include <poll.h>

#include "hal/fake/BytePipe.hpp"
#include "hal/linux/MonotonicClock.hpp"
#include "hal/linux/PtyPair.hpp"
#include "hal/test/SerialContract.hpp"

#include "CppUTest/TestHarness.h"

namespace {

class BytePipeRig final : public hal::test::SerialRig {
public:
    bool open() override { return true; }
    hal::SerialPort& a() override { return m_pipe.endA(); }
    hal::SerialPort& b() override { return m_pipe.endB(); }
    bool wait() override { return true; }
    size_t overflowBytes() const override { return 3 * 8192; }

private:
    hal::fake::BytePipe<8192> m_pipe;
};

// The real tty layer at the TELEM2 rate. Waiting is poll() on both ends, never a fixed sleep,
// under a 10 s overall deadline that only a broken link can reach.
class PtyRig final : public hal::test::SerialRig {
public:
    bool open() override {
        m_deadline_us = m_clock.nowUs() + 10000000u;
        return m_pty.open(921600) == common::Status::kOk;
    }
    hal::SerialPort& a() override { return m_pty.master(); }
    hal::SerialPort& b() override { return m_pty.slave(); }
    bool wait() override {
        pollfd p[2] = {{m_pty.master().nativeHandle(), POLLIN | POLLOUT, 0},
                       {m_pty.slave().nativeHandle(), POLLIN | POLLOUT, 0}};
        (void)::poll(p, 2, 20);
        return m_clock.nowUs() < m_deadline_us;
    }
    // Far beyond what the kernel buffers for a pty (tens of KiB), so a write must come up short.
    size_t overflowBytes() const override { return 1u << 20; }

private:
    hal::linux::PtyPair m_pty;
    hal::linux::MonotonicClock m_clock;
    uint64_t m_deadline_us = 0;
};

}  // namespace

TEST_GROUP(SerialContract_BytePipe) {
    BytePipeRig rig;
};
KESTREL_SERIAL_CONTRACT(SerialContract_BytePipe)

TEST_GROUP(SerialContract_TermiosPty) {
    PtyRig rig;
};
KESTREL_SERIAL_CONTRACT(SerialContract_TermiosPty)
