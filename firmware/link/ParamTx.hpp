// SPDX-License-Identifier: MIT
#pragma once
#include "firmware/link/Outbox.hpp"
#include "mavlink_gen/services/ParamServer.hpp"
#include "mavlink_gen/services/StatusText.hpp"

namespace fw {

// Where the parameter server's answers go: PARAM_VALUE straight into the outbox, texts into the
// STATUSTEXT queue (which cuts long ones into chunks) that mav_tx drains.
class ParamTx final : public mavlink_gen::services::ParamTransport {
public:
    ParamTx(Outbox& outbox, mavlink_gen::services::StatusTextQueue& texts) noexcept : m_outbox(outbox), m_texts(texts) {}
    void sendParamValue(const mavlink_gen::ParamValue& v) noexcept override { (void)m_outbox.post(v); }
    void sendStatusText(uint8_t severity, const char* text) noexcept override {
        (void)m_texts.post(static_cast<mavlink_gen::services::Severity>(severity), text);
    }

private:
    Outbox& m_outbox;
    mavlink_gen::services::StatusTextQueue& m_texts;
};

}  // namespace fw
