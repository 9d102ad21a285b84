// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string>

#include "hal/params/ParamFile.hpp"
#include "mavlink_gen/services/ParamServer.hpp"

// When to write the .params file: once the server's values have stopped changing for a moment
// (a ground station slider sends a burst of sets; the SD card should see one write), and again
// later if a write failed. Call poll() from the firmware's slow loop.
namespace hal::params {

class ParamAutosave {
public:
    static constexpr uint64_t kSettleUs = 500000;
    static constexpr uint64_t kRetryUs = 5000000;

    explicit ParamAutosave(std::string path, ParamFileHeader header = {}) noexcept
        : m_path(std::move(path)), m_header(std::move(header)) {}

    // Saves when the server is dirty and its last change is kSettleUs old (or a failed save is
    // kRetryUs old). Returns true when it wrote the file now.
    bool poll(mavlink_gen::services::ParamServer& server, uint64_t now_us);

    uint32_t saves() const noexcept { return m_saves; }
    uint32_t failures() const noexcept { return m_failures; }
    const std::string& lastError() const noexcept { return m_lastError; }

private:
    std::string m_path;
    ParamFileHeader m_header;
    uint32_t m_seenChanges = 0;
    uint64_t m_changedUs = 0;
    uint64_t m_failedUs = 0;
    bool m_failedOnce = false;
    uint32_t m_saves = 0;
    uint32_t m_failures = 0;
    std::string m_lastError;
};

}  // namespace hal::params
