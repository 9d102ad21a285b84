// SPDX-License-Identifier: MIT
// A ground station session as QGroundControl runs it, through the router: download every
// parameter (re-requesting a lost one by index), then set one and see it confirmed.
#include <map>
#include <string>
#include <vector>

#include "mavlink/Messages.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/Parser.hpp"
#include "mavlink_gen/services/Router.hpp"
#include "mavlink_gen/services/test/ParamPeer.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using mavlink_gen::services::Router;

namespace {
// The GCS end of a byte link: parses what the router sends it, keeps PARAM_VALUEs by name.
struct Gcs final : mavlink_gen::services::LinkOutput, mavlink_gen::FrameSink {
    mavlink_gen::Parser parser;
    std::map<std::string, mavlink_gen::ParamValue> params;
    std::vector<uint16_t> indices;
    size_t drop_index = 0xFFFF;  // simulate one lost PARAM_VALUE
    bool write(common::ConstByteSpan f) noexcept override {
        parser.push(f, *this);
        return true;
    }
    void onFrame(const mavlink_gen::FrameView& f) noexcept override {
        if (f.msgid != mavlink_gen::ParamValue::kMsgId) return;
        mavlink_gen::ParamValue v;
        unpack(f.payload.data(), f.payload.size(), v);
        if (v.param_index == drop_index) {
            drop_index = 0xFFFF;
            return;
        }
        params[services_test::idOf(v)] = v;
        indices.push_back(v.param_index);
    }
};
struct Autopilot final : mavlink_gen::services::LinkOutput {
    size_t frames = 0;
    bool write(common::ConstByteSpan) noexcept override {
        ++frames;
        return true;
    }
};
// kestrel: the server behind the router's local link.
struct Kestrel final : mavlink_gen::FrameSink, services_test::ParamRecorder {
    Router* router = nullptr;
    mavlink_gen::services::ParamServer* server = nullptr;
    mavlink_gen::Framer framer{1, 191};
    size_t link = 0;
    uint64_t now_us = 0;
    void onFrame(const mavlink_gen::FrameView& f) noexcept override { server->onFrame(f, now_us, *this); }
    void sendParamValue(const mavlink_gen::ParamValue& v) noexcept override {
        uint8_t buf[mavlink_gen::kMaxFrameLen];
        const size_t n = framer.write(common::ByteSpan(buf, sizeof buf), v);
        router->input(link, common::ConstByteSpan(buf, n), now_us);
    }
};
}  // namespace

TEST_GROUP(GcsSession) {
    services_test::ParamFixture fx;
    Router router;
    Gcs gcs;
    Autopilot ap;
    Kestrel kestrel;
    mavlink_gen::Framer gcs_framer{255, 190};
    size_t gcs_link = 0;
    void setup() override {
        CHECK(fx.server.init() == common::Status::kOk);
        router.addLink(ap);
        gcs_link = static_cast<size_t>(router.addLink(gcs));
        kestrel.router = &router;
        kestrel.server = &fx.server;
        kestrel.link = static_cast<size_t>(router.addLocal(1, 191, kestrel));
    }
    template <typename M>
    void send(const M& m) {
        uint8_t buf[mavlink_gen::kMaxFrameLen];
        const size_t n = gcs_framer.write(common::ByteSpan(buf, sizeof buf), m);
        router.input(gcs_link, common::ConstByteSpan(buf, n), kestrel.now_us);
    }
    void run(uint64_t until_us) {
        for (; kestrel.now_us < until_us; kestrel.now_us += 1000) fx.server.update(kestrel.now_us, kestrel);
    }
};

TEST(GcsSession, DownloadsEveryParameterAndRecoversALostOne) {
    gcs.drop_index = 2;
    mavlink_gen::ParamRequestList list;
    list.target_system = 1;
    list.target_component = 0;  // MAV_COMP_ID_ALL, as QGroundControl asks
    send(list);
    run(100000);
    LONGS_EQUAL(6, gcs.params.size());
    // QGroundControl re-requests the missing index by PARAM_REQUEST_READ.
    mavlink_gen::ParamRequestRead read;
    read.target_system = 1;
    read.target_component = 191;
    read.param_index = 2;
    send(read);
    LONGS_EQUAL(7, gcs.params.size());
    for (const auto& p : gcs.params) LONGS_EQUAL(7, p.second.param_count);
    DOUBLES_EQUAL(60.0, gcs.params["KST_ALT_MAX"].param_value, 0);
    LONGS_EQUAL(7, services_test::fromBytewise(gcs.params["KST_COUNT"].param_value));
    LONGS_EQUAL(1, gcs.params.count("KST_SPEED_MAX_XY"));
}

TEST(GcsSession, SetIsConfirmedAndNothingReachesTheAutopilotButTheBroadcastValue) {
    mavlink_gen::ParamSet set;
    set.target_system = 1;
    set.target_component = 191;
    services_test::setId(set.param_id, "KST_SPEED_MAX_XY");
    set.param_value = 7.5f;
    set.param_type = 9;
    send(set);
    DOUBLES_EQUAL(7.5, gcs.params["KST_SPEED_MAX_XY"].param_value, 0);
    DOUBLES_EQUAL(7.5, fx.t.speed16, 0);
    LONGS_EQUAL(1, ap.frames);  // the PARAM_VALUE (untargeted), never the PARAM_SET
    CHECK_TRUE(fx.server.dirty());
}
