// SPDX-License-Identifier: MIT
#include "firmware/link/Outbox.hpp"
#include "hal/fake/BytePipe.hpp"
#include "mavlink_gen/services/Messages.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

namespace {
// A port that accepts at most `budget` bytes per write: a slow UART.
class TrickleSerial final : public hal::SerialPort {
public:
    explicit TrickleSerial(size_t budget) : m_budget(budget) {}
    common::Status read(common::ByteSpan, size_t& n) noexcept override { n = 0; return common::Status::kWouldBlock; }
    common::Status write(common::ConstByteSpan src, size_t& n) noexcept override {
        n = src.size() < m_budget ? src.size() : m_budget;
        for (size_t i = 0; i < n && m_len < sizeof m_bytes; ++i) m_bytes[m_len++] = src[i];
        return common::Status::kOk;
    }
    uint8_t m_bytes[8192];
    size_t m_len = 0;

private:
    size_t m_budget;
};
}  // namespace

TEST_GROUP(Outbox){};

TEST(Outbox, PartialWritesKeepTheRestInOrder) {
    fw::Outbox box(1, 191);
    TrickleSerial port(7);
    for (int i = 0; i < 3; ++i) CHECK_TRUE(box.post(mavlink_gen::services::companionHeartbeat(4)));
    const size_t total = box.queuedBytes();
    int drains = 0;
    while (box.queuedBytes() > 0 && drains < 100) {
        CHECK(box.drain(port) == common::Status::kOk);
        ++drains;
    }
    LONGS_EQUAL(total, port.m_len);
    CHECK(drains > 3);
    // Three frames back to back, sequence numbers 0, 1, 2
    const size_t frame = total / 3;
    LONGS_EQUAL(0xFD, port.m_bytes[0]);
    LONGS_EQUAL(0xFD, port.m_bytes[frame]);
    LONGS_EQUAL(1, port.m_bytes[frame + 4]);
    LONGS_EQUAL(2, port.m_bytes[2 * frame + 4]);
}

TEST(Outbox, FullQueueDropsWholeFramesAndCounts) {
    fw::Outbox box(1, 191);
    const auto sp = mavlink_gen::services::velocitySetpoint(0, 1, 2, 3, 0, 1, 1);
    uint32_t accepted = 0;
    for (int i = 0; i < 200; ++i) accepted += box.post(sp) ? 1u : 0u;
    CHECK(accepted < 200);
    LONGS_EQUAL(200 - accepted, box.framesDropped());
    // What is queued is a whole number of frames
    CHECK(box.queuedBytes() % (box.queuedBytes() / accepted) == 0);
    CHECK(box.queuedBytes() <= fw::Outbox::kCapacityBytes);
}
