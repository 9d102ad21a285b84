// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/config/ExecutiveCfg.hpp"

namespace fw {

// Start-jitter distribution in fixed bins (no heap, O(1) record). Percentiles are reported as
// the upper edge of the bin that holds them, so they never understate; max is exact.
class JitterHistogram {
public:
    static constexpr uint32_t kBins = cfg::kJitterBins;
    static constexpr uint32_t kBinUs = cfg::kJitterBinUs;

    void record(uint64_t jitter_us) noexcept {
        const uint64_t bin = jitter_us / kBinUs;
        ++m_counts[bin < kBins ? bin : kBins];
        ++m_total;
        if (jitter_us > m_max_us) m_max_us = jitter_us;
    }
    // p in [0, 100]. Returns 0 for an empty histogram.
    uint64_t percentileUs(uint32_t p) const noexcept {
        if (m_total == 0) return 0;
        const uint64_t rank = (m_total * p + 99u) / 100u;  // ceil(total * p / 100), at least 1
        uint64_t seen = 0;
        for (uint32_t b = 0; b <= kBins; ++b) {
            seen += m_counts[b];
            if (seen >= (rank == 0 ? 1 : rank)) {
                if (b == kBins) return m_max_us;
                const uint64_t edge = static_cast<uint64_t>(b + 1) * kBinUs - 1;
                return edge < m_max_us ? edge : m_max_us;
            }
        }
        return m_max_us;
    }
    uint64_t maxUs() const noexcept { return m_max_us; }
    uint64_t total() const noexcept { return m_total; }
    uint32_t binCount(uint32_t b) const noexcept { return b <= kBins ? m_counts[b] : 0; }

private:
    uint32_t m_counts[kBins + 1]{};
    uint64_t m_total = 0;
    uint64_t m_max_us = 0;
};

}  // namespace fw
