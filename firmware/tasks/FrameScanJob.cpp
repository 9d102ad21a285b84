// SPDX-License-Identifier: MIT
#include "firmware/tasks/FrameScanJob.hpp"

#include "firmware/config/AppCfg.hpp"

namespace fw {

void FrameScanJob::begin(const hal::FrameBuffer& frame) noexcept {
    m_frame = &frame;
    m_row = 0;
    m_rows = frame.height_px / kBlockPx * kBlockPx;
    m_best = BrightSpot{};
    m_best.sequence = frame.sequence;
}

uint8_t FrameScanJob::lumaAt(uint32_t x, uint32_t y) const noexcept {
    const hal::FrameBuffer& f = *m_frame;
    const uint8_t* row = f.data + static_cast<size_t>(y) * f.stride_bytes;
    switch (f.format) {
        case hal::PixelFormat::kGray8: return row[x];
        case hal::PixelFormat::kYuyv: return row[2u * x];  // Y0 U Y1 V: luma on even bytes
        case hal::PixelFormat::kRgb24: {
            const uint8_t* p = row + 3u * x;
            return static_cast<uint8_t>((77u * p[0] + 150u * p[1] + 29u * p[2]) >> 8);
        }
    }
    return 0;
}

void FrameScanJob::stepUnit() noexcept {
    // One unit: one band of kDetectTileRows rows, summed per 16x16 block.
    const hal::FrameBuffer& f = *m_frame;
    const uint32_t band_end = m_row + cfg::kDetectTileRows < m_rows ? m_row + cfg::kDetectTileRows : m_rows;
    for (uint32_t by = m_row; by < band_end; by += kBlockPx) {
        for (uint32_t bx = 0; bx + kBlockPx <= f.width_px; bx += kBlockPx) {
            uint32_t sum = 0;
            for (uint32_t y = by; y < by + kBlockPx; ++y) {
                for (uint32_t x = bx; x < bx + kBlockPx; ++x) sum += lumaAt(x, y);
            }
            const uint32_t mean = sum / (kBlockPx * kBlockPx);
            if (mean > m_best.mean_luma) {
                m_best.mean_luma = mean;
                m_best.x_px = bx + kBlockPx / 2;
                m_best.y_px = by + kBlockPx / 2;
            }
        }
    }
    m_row = band_end;
    if (m_row >= m_rows) {
        m_result = m_best;
        ++m_completed;
    }
}

}  // namespace fw
