// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Ring.hpp"
#include "common/Status.hpp"
#include "mavlink/Messages.hpp"

// STATUSTEXT for kestrel's events: a fixed text builder (no printf, no heap) and a queue that
// splits texts longer than one message into chunks joined by the id / chunk_seq extension fields.
namespace mavlink_gen::services {

// MAV_SEVERITY.
enum class Severity : uint8_t {
    kEmergency = 0, kAlert = 1, kCritical = 2, kError = 3, kWarning = 4, kNotice = 5, kInfo = 6, kDebug = 7
};

// Appends into a fixed buffer; what does not fit is cut and remembered as truncated().
class TextBuilder {
public:
    static constexpr size_t kCapacity = 200;  // four STATUSTEXT chunks

    TextBuilder& add(const char* s) noexcept;
    TextBuilder& add(const char* s, size_t max_len) noexcept;  // stops at NUL or max_len
    TextBuilder& add(char c) noexcept;
    TextBuilder& addInt(int64_t v) noexcept;
    // Fixed point with up to `decimals` digits, trailing zeros dropped ("1.5", "-0.25", "3").
    TextBuilder& addNumber(double v, uint8_t decimals = 3) noexcept;

    const char* c_str() const noexcept { return m_buf; }
    size_t size() const noexcept { return m_len; }
    bool truncated() const noexcept { return m_truncated; }
    void clear() noexcept { m_len = 0; m_buf[0] = '\0'; m_truncated = false; }

private:
    char m_buf[kCapacity + 1] = {};
    size_t m_len = 0;
    bool m_truncated = false;
};

// Chunks waiting to be sent. A text of up to 50 characters is one message with id 0. A longer one
// becomes up to four chunks sharing a non-zero id with chunk_seq 0, 1, ...; the chunk that holds
// the end carries a NUL, which is how receivers (QGroundControl, PX4) know it is complete, so a
// text whose length is a multiple of 50 gets one more, empty chunk.
class StatusTextQueue {
public:
    static constexpr size_t kTextLen = sizeof(Statustext{}.text);  // 50
    static constexpr size_t kMaxChunks = 5;
    static constexpr size_t kCapacity = 16;  // chunks queued

    // kOk: queued (possibly cut to TextBuilder::kCapacity, counted); kFull: no room for all its
    // chunks, nothing queued (counted).
    [[nodiscard]] common::Status post(Severity severity, const char* text) noexcept;
    bool pop(Statustext& out) noexcept { return m_queue.pop(out) == common::Status::kOk; }
    size_t pending() const noexcept { return m_queue.size(); }

    uint32_t posted() const noexcept { return m_posted; }
    uint32_t dropped() const noexcept { return m_dropped; }
    uint32_t truncated() const noexcept { return m_truncated; }

private:
    common::Ring<Statustext, kCapacity> m_queue;
    uint16_t m_nextId = 1;
    uint32_t m_posted = 0;
    uint32_t m_dropped = 0;
    uint32_t m_truncated = 0;
};

// The event texts the firmware reports, worded once here.
namespace events {
void modeChanged(StatusTextQueue& q, const char* from, const char* to) noexcept;
void targetAcquired(StatusTextQueue& q, uint32_t track_id, float range_m) noexcept;
void targetLost(StatusTextQueue& q, uint32_t track_id) noexcept;
void fault(StatusTextQueue& q, const char* what) noexcept;
}  // namespace events

}  // namespace mavlink_gen::services
