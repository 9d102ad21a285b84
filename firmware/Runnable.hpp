// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

namespace fw {

// What the executive hands every task: which minor frame this is and when it was due.
struct Tick {
    uint64_t frame_index;     // minor frames since start, skipped frames included
    uint32_t minor;           // frame_index modulo the major frame
    uint64_t frame_start_us;  // the frame's nominal (deadline) start time
};

// A task body. Must return within its row's budget; long work goes through a JobSlicer.
class Runnable {
public:
    virtual void run(const Tick& tick) noexcept = 0;

protected:
    ~Runnable() = default;
};

}  // namespace fw
