// SPDX-License-Identifier: MIT
// The command client against a scripted autopilot: retries, timeouts, each MAV_RESULT.
#include "mavlink_gen/services/CommandClient.hpp"
#include "mavlink_gen/services/Messages.hpp"
#include "mavlink_gen/services/test/Peer.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using mavlink_gen::services::CommandClient;
using mavlink_gen::services::CommandOutcome;
using services_test::deliver;

TEST_GROUP(CommandClient) {
    CommandClient client{1, 191};
    services_test::RecordingTransport link;
    mavlink_gen::CommandLong offboard = mavlink_gen::services::setModeCommand(1, 1, true, 6, 0);
    void ack(uint16_t command, uint8_t result, uint64_t t_us, uint8_t progress = 0) {
        mavlink_gen::CommandAck a;
        a.command = command;
        a.result = result;
        a.progress = progress;
        a.target_system = 1;
        a.target_component = 191;
        deliver(a, 1, 1, [&](const mavlink_gen::FrameView& f) { client.onFrame(f, t_us); });
    }
};

TEST(CommandClient, SetModeCommandAsPx4ReadsIt) {
    LONGS_EQUAL(176, offboard.command);
    DOUBLES_EQUAL(129.0, offboard.param1, 0);  // CUSTOM_MODE_ENABLED | SAFETY_ARMED
    DOUBLES_EQUAL(6.0, offboard.param2, 0);
    DOUBLES_EQUAL(0.0, offboard.param3, 0);
    DOUBLES_EQUAL(1.0, mavlink_gen::services::setModeCommand(1, 1, false, 4, 4).param1, 0);
}

TEST(CommandClient, RetriesThreeTimesWithConfirmationCountingUpThenTimesOut) {
    CHECK(client.send(offboard, 0, link) == common::Status::kOk);
    for (uint64_t t = 0; t <= 2100000; t += 10000) client.update(t, link);
    LONGS_EQUAL(4, link.sent.size());
    for (uint8_t i = 0; i < 4; ++i) LONGS_EQUAL(i, link.sent[i].confirmation);
    CommandOutcome o;
    CHECK_TRUE(client.takeOutcome(o));
    CHECK_TRUE(o.timed_out);
    LONGS_EQUAL(4, o.attempts);
    LONGS_EQUAL(1, client.timeouts());
    CHECK_FALSE(client.outstanding(176));
}

TEST(CommandClient, AckOnSecondAttemptEndsIt) {
    CHECK(client.send(offboard, 0, link) == common::Status::kOk);
    client.update(600000, link);  // first attempt timed out: resend
    ack(176, 0, 650000);
    client.update(2000000, link);
    LONGS_EQUAL(2, link.sent.size());
    CommandOutcome o;
    CHECK_TRUE(client.takeOutcome(o));
    CHECK_FALSE(o.timed_out);
    LONGS_EQUAL(0, o.result);
    LONGS_EQUAL(2, o.attempts);
}

TEST(CommandClient, EveryMavResultIsSurfaced) {
    for (uint8_t result = 0; result <= 10; ++result) {
        if (result == 5) continue;  // IN_PROGRESS is not final
        CHECK(client.send(offboard, 0, link) == common::Status::kOk);
        ack(176, result, 1000);
        CommandOutcome o;
        CHECK_TRUE(client.takeOutcome(o));
        LONGS_EQUAL(result, o.result);
        CHECK_FALSE(o.timed_out);
    }
}

TEST(CommandClient, InProgressKeepsWaitingWithoutRetrying) {
    CHECK(client.send(offboard, 0, link) == common::Status::kOk);
    ack(176, 5, 100000, 30);
    for (uint64_t t = 100000; t < 1500000; t += 10000) client.update(t, link);
    LONGS_EQUAL(1, link.sent.size());
    CHECK_TRUE(client.outstanding(176));
    ack(176, 0, 1500000);
    CommandOutcome o;
    CHECK_TRUE(client.takeOutcome(o));
    LONGS_EQUAL(0, o.result);
    LONGS_EQUAL(30, o.progress);
}

TEST(CommandClient, OneOutstandingPerCommandIdAndFixedSlots) {
    CHECK(client.send(offboard, 0, link) == common::Status::kOk);
    CHECK(client.send(offboard, 0, link) == common::Status::kFull);
    mavlink_gen::CommandLong other = offboard;
    for (uint16_t id = 400; id < 403; ++id) {
        other.command = id;
        CHECK(client.send(other, 0, link) == common::Status::kOk);
    }
    other.command = 500;
    CHECK(client.send(other, 0, link) == common::Status::kFull);  // all 4 slots busy
    LONGS_EQUAL(2, client.refusedBusy());
}

TEST(CommandClient, AckForSomeoneElseIsIgnored) {
    CHECK(client.send(offboard, 0, link) == common::Status::kOk);
    mavlink_gen::CommandAck a;
    a.command = 176;
    a.target_system = 255;  // a ground station's command
    a.target_component = 190;
    deliver(a, 1, 1, [&](const mavlink_gen::FrameView& f) { CHECK_FALSE(client.onFrame(f, 10)); });
    CHECK_TRUE(client.outstanding(176));
}
