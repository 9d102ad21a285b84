// SPDX-License-Identifier: MIT
#include "hal/params/ParamAutosave.hpp"

namespace hal::params {

bool ParamAutosave::poll(mavlink_gen::services::ParamServer& server, uint64_t now_us) {
    const uint32_t changes = server.changeCount();
    if (changes != m_seenChanges) {
        m_seenChanges = changes;
        m_changedUs = now_us;
    }
    if (!server.dirty() || now_us - m_changedUs < kSettleUs) return false;
    if (m_failedOnce && now_us - m_failedUs < kRetryUs) return false;
    std::string error;
    if (!saveParamFile(m_path, server, &error, m_header)) {
        ++m_failures;
        m_lastError = error;
        m_failedOnce = true;
        m_failedUs = now_us;
        return false;
    }
    m_failedOnce = false;
    server.markSaved(changes);
    ++m_saves;
    return true;
}

}  // namespace hal::params
