// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Ring.hpp"
#include "common/Status.hpp"
#include "mavlink/Messages.hpp"
#include "mavlink_gen/Frame.hpp"

namespace mavlink_gen::services {

// Where the client's COMMAND_LONG frames go (the firmware frames them onto the link).
class CommandTransport {
public:
    virtual void sendCommand(const CommandLong& cmd) noexcept = 0;

protected:
    ~CommandTransport() = default;
};

// How a command ended. result is the MAV_RESULT of the final ack; timed_out when no final ack
// came after every retry (result is then meaningless).
struct CommandOutcome {
    uint16_t command = 0;
    uint8_t result = 0;
    bool timed_out = false;
    uint8_t attempts = 0;
    uint8_t progress = 0;   // of the last IN_PROGRESS ack
    uint32_t elapsed_us = 0;
};

// COMMAND_LONG with acknowledgement, as MAVSDK does it: 0.5 s per attempt, 3 retries with
// the confirmation field counting up; IN_PROGRESS keeps the command waiting (without retrying)
// up to a hard limit; one outstanding command per id; a fixed number of slots.
class CommandClient {
public:
    static constexpr size_t kSlots = 4;
    static constexpr uint64_t kAckTimeoutUs = 500000;
    static constexpr uint8_t kRetries = 3;
    static constexpr uint64_t kInProgressLimitUs = 10000000;

    CommandClient(uint8_t own_sysid, uint8_t own_compid) noexcept : m_sysid(own_sysid), m_compid(own_compid) {}

    // kOk: sent; kFull: this command id is already outstanding, or every slot is busy.
    [[nodiscard]] common::Status send(const CommandLong& cmd, uint64_t now_us, CommandTransport& link) noexcept;
    // Feeds a received frame; returns true when it was an ack for one of ours.
    bool onFrame(const FrameView& f, uint64_t now_us) noexcept;
    // Retransmits and times out; call every cycle.
    void update(uint64_t now_us, CommandTransport& link) noexcept;
    // Oldest finished command, if any.
    bool takeOutcome(CommandOutcome& out) noexcept { return m_done.pop(out) == common::Status::kOk; }

    bool outstanding(uint16_t command) const noexcept;
    uint32_t retransmissions() const noexcept { return m_retransmissions; }
    uint32_t timeouts() const noexcept { return m_timeouts; }
    uint32_t refusedBusy() const noexcept { return m_refusedBusy; }
    uint32_t unmatchedAcks() const noexcept { return m_unmatchedAcks; }
    uint32_t outcomesLost() const noexcept { return m_outcomesLost; }

private:
    struct Slot {
        bool busy = false;
        bool in_progress = false;
        CommandLong cmd;
        uint64_t first_us = 0;
        uint64_t deadline_us = 0;
        uint8_t attempts = 0;
        uint8_t progress = 0;
    };
    void finish(Slot& s, uint8_t result, bool timed_out, uint64_t now_us) noexcept;

    uint8_t m_sysid;
    uint8_t m_compid;
    Slot m_slots[kSlots];
    common::Ring<CommandOutcome, 8> m_done;
    uint32_t m_retransmissions = 0;
    uint32_t m_timeouts = 0;
    uint32_t m_refusedBusy = 0;
    uint32_t m_unmatchedAcks = 0;
    uint32_t m_outcomesLost = 0;
};

}  // namespace mavlink_gen::services
