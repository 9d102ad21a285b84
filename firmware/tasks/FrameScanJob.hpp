// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/JobSlicer.hpp"
#include "hal/Frame.hpp"

namespace fw {

// The detection slot's workload until the int8 detector is wired in: a luminance scan of the
// frame in row tiles that finds the brightest 16x16 block. It is real work on real pixels with
// the same shape as an inference (bounded units, resumable across frames), so the executive,
// the slicer and the no-heap proof are exercised end to end.
struct BrightSpot {
    uint32_t x_px = 0;
    uint32_t y_px = 0;
    uint32_t mean_luma = 0;
    uint32_t sequence = 0;  // frame it came from
};

class FrameScanJob final : public ResumableJob {
public:
    static constexpr uint32_t kBlockPx = 16;

    void begin(const hal::FrameBuffer& frame) noexcept;
    bool busy() const noexcept override { return m_frame != nullptr && m_row < m_rows; }
    void stepUnit() noexcept override;

    // The result of the last finished scan; valid once completed() > 0.
    const BrightSpot& result() const noexcept { return m_result; }
    uint64_t completed() const noexcept { return m_completed; }

private:
    uint8_t lumaAt(uint32_t x, uint32_t y) const noexcept;

    const hal::FrameBuffer* m_frame = nullptr;
    uint32_t m_row = 0;
    uint32_t m_rows = 0;
    BrightSpot m_best;
    BrightSpot m_result;
    uint64_t m_completed = 0;
};

}  // namespace fw
