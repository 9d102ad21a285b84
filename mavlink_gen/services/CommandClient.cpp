// SPDX-License-Identifier: MIT
#include "mavlink_gen/services/CommandClient.hpp"

namespace mavlink_gen::services {
namespace {
constexpr uint8_t kResultInProgress = 5;
}

bool CommandClient::outstanding(uint16_t command) const noexcept {
    for (const Slot& s : m_slots) {
        if (s.busy && s.cmd.command == command) return true;
    }
    return false;
}

common::Status CommandClient::send(const CommandLong& cmd, uint64_t now_us, CommandTransport& link) noexcept {
    Slot* free_slot = nullptr;
    for (Slot& s : m_slots) {
        if (s.busy && s.cmd.command == cmd.command) {
            ++m_refusedBusy;
            return common::Status::kFull;
        }
        if (!s.busy && free_slot == nullptr) free_slot = &s;
    }
    if (free_slot == nullptr) {
        ++m_refusedBusy;
        return common::Status::kFull;
    }
    Slot& s = *free_slot;
    s = Slot{};
    s.busy = true;
    s.cmd = cmd;
    s.cmd.confirmation = 0;
    s.first_us = now_us;
    s.deadline_us = now_us + kAckTimeoutUs;
    s.attempts = 1;
    link.sendCommand(s.cmd);
    return common::Status::kOk;
}

bool CommandClient::onFrame(const FrameView& f, uint64_t now_us) noexcept {
    if (f.msgid != CommandAck::kMsgId || !f.crc_checked) return false;
    CommandAck ack;
    unpack(f.payload.data(), f.payload.size(), ack);
    // target fields are extensions: zero from senders that trim or predate them means "anyone".
    if ((ack.target_system != 0 && ack.target_system != m_sysid) ||
        (ack.target_component != 0 && ack.target_component != m_compid)) return false;
    for (Slot& s : m_slots) {
        if (!s.busy || s.cmd.command != ack.command) continue;
        if (s.cmd.target_system != 0 && f.sysid != s.cmd.target_system) continue;
        if (ack.result == kResultInProgress) {
            s.in_progress = true;
            s.progress = ack.progress;
            const uint64_t next = now_us + kAckTimeoutUs * 4;  // progress must keep coming
            const uint64_t limit = s.first_us + kInProgressLimitUs;
            s.deadline_us = next < limit ? next : limit;
            return true;
        }
        finish(s, ack.result, false, now_us);
        return true;
    }
    ++m_unmatchedAcks;
    return false;
}

void CommandClient::update(uint64_t now_us, CommandTransport& link) noexcept {
    for (Slot& s : m_slots) {
        if (!s.busy || now_us < s.deadline_us) continue;
        if (s.in_progress) {
            // IN_PROGRESS is not retried: the autopilot has the command. Its progress acks
            // stopped coming, or it ran past the hard limit: give up and say so.
            finish(s, kResultInProgress, true, now_us);
            continue;
        }
        if (s.attempts > kRetries) {
            finish(s, 0, true, now_us);
            continue;
        }
        ++s.cmd.confirmation;
        ++s.attempts;
        s.deadline_us = now_us + kAckTimeoutUs;
        ++m_retransmissions;
        link.sendCommand(s.cmd);
    }
}

void CommandClient::finish(Slot& s, uint8_t result, bool timed_out, uint64_t now_us) noexcept {
    CommandOutcome o;
    o.command = s.cmd.command;
    o.result = result;
    o.timed_out = timed_out;
    o.attempts = s.attempts;
    o.progress = s.progress;
    const uint64_t elapsed = now_us - s.first_us;
    o.elapsed_us = elapsed > UINT32_MAX ? UINT32_MAX : static_cast<uint32_t>(elapsed);
    if (timed_out) ++m_timeouts;
    if (m_done.push(o) != common::Status::kOk) ++m_outcomesLost;
    s.busy = false;
}

}  // namespace mavlink_gen::services
