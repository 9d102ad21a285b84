// SPDX-License-Identifier: MIT
// The router with in-memory links: autopilot, ground station and kestrel's local endpoint.
#include <cstdint>
#include <vector>

#include "mavlink/Messages.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/services/ParamServer.hpp"
#include "mavlink_gen/services/Router.hpp"
#include "mavlink_gen/services/test/ParamPeer.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using mavlink_gen::services::Router;
using Bytes = std::vector<uint8_t>;

namespace {
struct MemLink : mavlink_gen::services::LinkOutput {
    std::vector<Bytes> frames;
    bool accept = true;
    bool write(common::ConstByteSpan f) noexcept override {
        if (!accept) return false;
        frames.emplace_back(f.begin(), f.end());
        return true;
    }
};

struct Got {
    uint32_t msgid;
    uint8_t sysid;
    uint8_t compid;
};
struct LocalSink : mavlink_gen::FrameSink {
    std::vector<Got> got;
    void onFrame(const mavlink_gen::FrameView& f) noexcept override { got.push_back({f.msgid, f.sysid, f.compid}); }
};

struct Tap : mavlink_gen::services::FrameTap {
    size_t frames = 0;
    size_t duplicates = 0;
    void onLinkFrame(size_t, const mavlink_gen::FrameView&, uint64_t, bool dup) noexcept override {
        ++frames;
        if (dup) ++duplicates;
    }
};

template <typename M>
Bytes frame(const M& m, uint8_t sysid, uint8_t compid, uint8_t seq = 0) {
    uint8_t buf[mavlink_gen::kMaxFrameLen];
    const size_t n = mavlink_gen::encodeMessage(common::ByteSpan(buf, sizeof buf),
                                                mavlink_gen::FrameHeader{seq, sysid, compid}, m);
    return Bytes(buf, buf + n);
}

mavlink_gen::CommandLong command(uint8_t sys, uint8_t comp) {
    mavlink_gen::CommandLong c;
    c.target_system = sys;
    c.target_component = comp;
    c.command = 400;
    return c;
}
}  // namespace

TEST_GROUP(Router) {
    Router router;
    MemLink ap_out, gcs_out;
    LocalSink local;
    int ap = -1, gcs = -1, kst = -1;
    void setup() override {
        ap = router.addLink(ap_out);
        gcs = router.addLink(gcs_out);
        kst = router.addLocal(1, 191, local);
    }
    void in(int link, const Bytes& b, uint64_t t_us = 0) {
        router.input(static_cast<size_t>(link), common::ConstByteSpan(b.data(), b.size()), t_us);
    }
    void autopilotHeartbeat(uint8_t seq = 0, uint64_t t_us = 0) { in(ap, frame(mavlink_gen::Heartbeat{}, 1, 1, seq), t_us); }
    void gcsHeartbeat() { in(gcs, frame(mavlink_gen::Heartbeat{}, 255, 190)); }
};

TEST(Router, AutopilotHeartbeatReachesGcsAndKestrelButNotBack) {
    autopilotHeartbeat();
    LONGS_EQUAL(1, gcs_out.frames.size());
    LONGS_EQUAL(1, local.got.size());
    LONGS_EQUAL(0, ap_out.frames.size());
    CHECK(gcs_out.frames[0] == frame(mavlink_gen::Heartbeat{}, 1, 1));  // the bytes as received
    LONGS_EQUAL(1u << ap, router.linksOf(1, 1));
}

TEST(Router, ParamSetForKestrelStaysLocal) {
    autopilotHeartbeat();
    gcsHeartbeat();
    const size_t ap_before = ap_out.frames.size();
    mavlink_gen::ParamSet s;
    s.target_system = 1;
    s.target_component = 191;
    in(gcs, frame(s, 255, 190));
    LONGS_EQUAL(ap_before, ap_out.frames.size());
    LONGS_EQUAL(mavlink_gen::ParamSet::kMsgId, local.got.back().msgid);
}

TEST(Router, CommandForTheAutopilotGoesOnlyToTheAutopilot) {
    autopilotHeartbeat();
    const size_t local_before = local.got.size();
    in(gcs, frame(command(1, 1), 255, 190));
    LONGS_EQUAL(1, ap_out.frames.size());
    LONGS_EQUAL(local_before, local.got.size());
    LONGS_EQUAL(1, gcs_out.frames.size());  // only the heartbeat
}

TEST(Router, ComponentZeroReachesEveryLinkOfThatSystem) {
    autopilotHeartbeat();
    mavlink_gen::ParamRequestList r;
    r.target_system = 1;
    r.target_component = 0;
    in(gcs, frame(r, 255, 190));
    LONGS_EQUAL(1, ap_out.frames.size());
    LONGS_EQUAL(mavlink_gen::ParamRequestList::kMsgId, local.got.back().msgid);
}

TEST(Router, UnseenComponentOfAKnownSystemGoesToItsLinksButNotKestrel) {
    autopilotHeartbeat();
    const size_t local_before = local.got.size();
    in(gcs, frame(command(1, 100), 255, 190));  // a camera behind the autopilot that never spoke
    LONGS_EQUAL(1, ap_out.frames.size());
    LONGS_EQUAL(local_before, local.got.size());
}

TEST(Router, UnknownTargetSystemIsDroppedAndCounted) {
    autopilotHeartbeat();
    in(gcs, frame(command(7, 1), 255, 190));
    LONGS_EQUAL(0, ap_out.frames.size());
    LONGS_EQUAL(1, router.stats(static_cast<size_t>(gcs)).rx_unroutable);
}

TEST(Router, KestrelFramesGoToBothLinks) {
    in(kst, frame(mavlink_gen::Heartbeat{}, 1, 191));
    LONGS_EQUAL(1, ap_out.frames.size());
    LONGS_EQUAL(1, gcs_out.frames.size());
    LONGS_EQUAL(0, local.got.size());
}

TEST(Router, DuplicateOnAnotherLinkIsForwardedOnce) {
    MemLink radio2_out;
    const int radio2 = router.addLink(radio2_out);
    Tap tap;
    router.setTap(&tap);
    // GIVEN the autopilot heard over two radios WHEN the same frame arrives on both
    autopilotHeartbeat(5, 1000);
    in(radio2, frame(mavlink_gen::Heartbeat{}, 1, 1, 5), 2000);
    // THEN the ground station and kestrel get it once
    LONGS_EQUAL(1, gcs_out.frames.size());
    LONGS_EQUAL(1, local.got.size());
    LONGS_EQUAL(1, router.stats(static_cast<size_t>(radio2)).rx_duplicates);
    LONGS_EQUAL(2, tap.frames);
    LONGS_EQUAL(1, tap.duplicates);
    // and a later frame (next seq) passes again
    autopilotHeartbeat(6, 3000);
    LONGS_EQUAL(2, gcs_out.frames.size());
}

TEST(Router, SameFrameAfterTheWindowIsNew) {
    MemLink radio2_out;
    const int radio2 = router.addLink(radio2_out);
    autopilotHeartbeat(5, 0);
    in(radio2, frame(mavlink_gen::Heartbeat{}, 1, 1, 5), Router::kDedupWindowUs + 1);
    LONGS_EQUAL(2, gcs_out.frames.size());
}

TEST(Router, TwoLinksThatSeeEachOtherMakeNoLoop) {
    MemLink b_out, c_out;
    const int b = router.addLink(b_out);  // four links: ap, gcs, local, b ... c does not fit
    LONGS_EQUAL(Router::kNoLink, router.addLink(c_out));
    // GIVEN the GCS link and link b wired to each other outside kestrel
    autopilotHeartbeat(9);
    for (int round = 0; round < 10; ++round) {
        std::vector<Bytes> to_b, to_gcs;
        to_b.swap(gcs_out.frames);
        to_gcs.swap(b_out.frames);
        for (const Bytes& f : to_b) in(b, f, 100);
        for (const Bytes& f : to_gcs) in(gcs, f, 100);
    }
    // THEN the echoes were recognised and nothing circulates
    LONGS_EQUAL(0, gcs_out.frames.size() + b_out.frames.size());
    LONGS_EQUAL(0, ap_out.frames.size());
    LONGS_EQUAL(1, local.got.size());
    LONGS_EQUAL(1, router.stats(static_cast<size_t>(gcs)).rx_duplicates);
    LONGS_EQUAL(1, router.stats(static_cast<size_t>(b)).rx_duplicates);
}

TEST(Router, UnknownMessageIdIsBroadcastAsRawBytes) {
    const uint8_t payload[3] = {1, 2, 3};
    uint8_t buf[64];
    const size_t n = mavlink_gen::encodeFrameV2(common::ByteSpan(buf, sizeof buf), mavlink_gen::FrameHeader{0, 1, 1},
                                                60001, 77, payload, sizeof payload, nullptr);
    in(ap, Bytes(buf, buf + n));
    LONGS_EQUAL(1, gcs_out.frames.size());
    CHECK(gcs_out.frames[0] == Bytes(buf, buf + n));
    LONGS_EQUAL(0, router.linksOf(1, 1));  // an unverified frame teaches no route
}

TEST(Router, RefusedWriteIsCounted) {
    gcs_out.accept = false;
    autopilotHeartbeat();
    LONGS_EQUAL(1, router.stats(static_cast<size_t>(gcs)).tx_failed);
    LONGS_EQUAL(1, router.stats(static_cast<size_t>(gcs)).tx_frames);
}

// The parameter server behind the local link, answering synchronously from inside the router.
TEST(Router, ParamServerRepliesThroughTheRouter) {
    services_test::ParamFixture fx;
    CHECK(fx.server.init() == common::Status::kOk);
    Router r;
    MemLink a_out, g_out;
    const int a = r.addLink(a_out);
    const int g = r.addLink(g_out);
    struct Kestrel : mavlink_gen::FrameSink, mavlink_gen::services::ParamTransport {
        Router* router = nullptr;
        mavlink_gen::services::ParamServer* server = nullptr;
        mavlink_gen::Framer framer{1, 191};
        size_t link = 0;
        void onFrame(const mavlink_gen::FrameView& f) noexcept override { server->onFrame(f, 0, *this); }
        void sendParamValue(const mavlink_gen::ParamValue& v) noexcept override {
            uint8_t buf[mavlink_gen::kMaxFrameLen];
            const size_t n = framer.write(common::ByteSpan(buf, sizeof buf), v);
            router->input(link, common::ConstByteSpan(buf, n), 0);
        }
        void sendStatusText(uint8_t, const char*) noexcept override {}
    } k;
    k.router = &r;
    k.server = &fx.server;
    k.link = static_cast<size_t>(r.addLocal(1, 191, k));
    mavlink_gen::ParamRequestRead req;
    req.target_system = 1;
    req.target_component = 191;
    req.param_index = 0;
    const Bytes b = frame(req, 255, 190);
    r.input(static_cast<size_t>(g), common::ConstByteSpan(b.data(), b.size()), 0);
    LONGS_EQUAL(1, g_out.frames.size());
    LONGS_EQUAL(mavlink_gen::ParamValue::kMsgId, g_out.frames[0][7]);
    LONGS_EQUAL(1, a_out.frames.size());  // PARAM_VALUE has no target: every other link
    LONGS_EQUAL(0, r.stats(k.link).reentered);
    (void)a;
}
