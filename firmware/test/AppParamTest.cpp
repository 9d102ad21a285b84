// SPDX-License-Identifier: MIT
// The App's parameters as a ground station sees them: listed, read, set, refused with a reason,
// and applied to guidance once kestrel is not commanding.
#include <cstring>
#include <string>
#include <vector>

#include "firmware/App.hpp"
#include "guidance/ParamTable.hpp"
#include "hal/fake/BytePipe.hpp"
#include "hal/fake/PatternCamera.hpp"
#include "hal/fake/SteppedClock.hpp"
#include "mavlink/Messages.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/Parser.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

namespace {

struct Gcs : mavlink_gen::FrameSink {
    mavlink_gen::Framer framer{255, 190};
    mavlink_gen::Parser parser;
    std::vector<mavlink_gen::ParamValue> values;
    std::vector<std::string> texts;
    template <typename M>
    void send(const M& m, hal::SerialPort& port) {
        uint8_t buf[mavlink_gen::kMaxFrameLen];
        size_t w = 0;
        (void)port.write(common::ConstByteSpan(buf, framer.write(common::ByteSpan(buf, sizeof buf), m)), w);
    }
    void onFrame(const mavlink_gen::FrameView& f) noexcept override {
        if (f.msgid == mavlink_gen::ParamValue::kMsgId) {
            mavlink_gen::ParamValue v;
            unpack(f.payload.data(), f.payload.size(), v);
            values.push_back(v);
        } else if (f.msgid == mavlink_gen::Statustext::kMsgId) {
            mavlink_gen::Statustext t;
            unpack(f.payload.data(), f.payload.size(), t);
            texts.emplace_back(t.text, strnlen(t.text, sizeof t.text));
        }
    }
    const mavlink_gen::ParamValue* last(const char* id) const {
        for (auto it = values.rbegin(); it != values.rend(); ++it) {
            if (std::strncmp(it->param_id, id, 16) == 0) return &*it;
        }
        return nullptr;
    }
};

struct Rig {
    hal::fake::SteppedClock clock{0};
    hal::fake::BytePipe<65536> link;
    hal::fake::PatternCamera camera{clock, 64, 48, 33333};
    fw::App app{fw::AppHal{clock, link.endA(), camera, nullptr}, fw::AppConfig{}};
    Gcs gcs;
    void run(int frames) {
        for (int i = 0; i < frames; ++i) {
            app.runFrame();
            uint8_t buf[4096];
            size_t n = 0;
            while (link.endB().read(common::ByteSpan(buf, sizeof buf), n) == common::Status::kOk && n > 0) {
                gcs.parser.push(common::ConstByteSpan(buf, n), gcs);
            }
        }
    }
    void set(const char* id, float value) {
        mavlink_gen::ParamSet s;
        s.target_system = 1;
        s.target_component = 191;
        // MAVLink's 16-char id: no NUL when all 16 are used (s.param_id starts zeroed).
        std::memcpy(s.param_id, id, strnlen(id, sizeof s.param_id));
        s.param_value = value;
        s.param_type = 9;  // REAL32
        gcs.send(s, link.endB());
    }
};
Rig* g_rig = nullptr;

}  // namespace

TEST_GROUP(AppParams) {
    void setup() override {
        g_rig = new Rig();
        CHECK(g_rig->app.init() == common::Status::kOk);
    }
    void teardown() override { delete g_rig; }
};

TEST(AppParams, ListingSendsEveryParameterOnceWithIndexAndCount) {
    mavlink_gen::ParamRequestList req;
    req.target_system = 1;
    req.target_component = 191;
    g_rig->gcs.send(req, g_rig->link.endB());
    g_rig->run(100);
    const size_t n = guidance::paramCount();
    LONGS_EQUAL(n, g_rig->gcs.values.size());
    for (size_t i = 0; i < n; ++i) {
        LONGS_EQUAL(i, g_rig->gcs.values[i].param_index);
        LONGS_EQUAL(n, g_rig->gcs.values[i].param_count);
    }
    CHECK(g_rig->gcs.last("K1") != nullptr);
    CHECK(g_rig->gcs.last("LIM_SPEED_MPS") != nullptr);
}

TEST(AppParams, AcceptedSetIsEchoedAndAppliedToGuidance) {
    const uint32_t applied = g_rig->app.gnc().paramsApplied();
    g_rig->set("K1", 2.25f);
    g_rig->run(10);
    const auto* v = g_rig->gcs.last("K1");
    CHECK(v != nullptr);
    DOUBLES_EQUAL(2.25, v->param_value, 1e-6);
    CHECK(g_rig->app.gnc().paramsApplied() > applied);  // kestrel is not commanding: applies at once
    CHECK(g_rig->app.paramServer().dirty());             // and wants saving
}

TEST(AppParams, RefusedSetKeepsTheValueAndSaysWhy) {
    g_rig->set("LIM_SPEED_MPS", 50.0f);
    g_rig->run(10);
    const auto* v = g_rig->gcs.last("LIM_SPEED_MPS");
    CHECK(v != nullptr);
    DOUBLES_EQUAL(5.0, v->param_value, 1e-6);
    bool said = false;
    for (const auto& t : g_rig->gcs.texts) said = said || t.find("LIM_SPEED_MPS") != std::string::npos;
    CHECK_TRUE(said);
    CHECK_FALSE(g_rig->app.paramServer().dirty());
}

TEST(AppParams, NetParameterSwitchesTheModeManager) {
    CHECK_FALSE(g_rig->app.gnc().pipeline().modes().hasNet());
    g_rig->set("HAS_NET", 1.0f);
    g_rig->run(10);
    CHECK_TRUE(g_rig->app.gnc().pipeline().modes().hasNet());
}

namespace {

// Sets a parameter, lets the change reach guidance and the detector, and gives the detector's
// score floor then.
float floorAfterSetting(const char* name, float value) {
    g_rig->set(name, value);
    g_rig->run(40);
    return g_rig->app.detect().scoreThreshold();
}

}  // namespace

TEST(AppParams, ConfidenceThresholdBelowTheDecoderFloorLowersIt) {
    // GIVEN the detector at its default floor and CONF_MIN at 0.7
    DOUBLES_EQUAL(fw::Int8DetectTask::kDefaultScoreFloor, g_rig->app.detect().scoreThreshold(), 1e-6);
    // WHEN the operator lowers CONF_MIN under the floor, the decoder's floor follows it
    DOUBLES_EQUAL(0.3, floorAfterSetting("CONF_MIN", 0.3f), 1e-6);
    DOUBLES_EQUAL(0.3, g_rig->app.gnc().pipeline().confidenceMin(), 1e-6);
    // THEN a value above the floor restores it (the boxes in between still reach the logs)
    DOUBLES_EQUAL(fw::Int8DetectTask::kDefaultScoreFloor, floorAfterSetting("CONF_MIN", 0.9f), 1e-6);
    // AND zero does not open the decoder to every background anchor
    DOUBLES_EQUAL(fw::Int8DetectTask::kMinScoreFloor, floorAfterSetting("CONF_MIN", 0.0f), 1e-6);
}

TEST(AppParams, GroundThresholdBelowTheDecoderFloorLowersItToo) {
    // GIVEN CONF_GND at its 0.6, over the detector's default floor
    DOUBLES_EQUAL(0.6, g_rig->app.gnc().pipeline().confidenceGround(), 1e-6);
    DOUBLES_EQUAL(fw::Int8DetectTask::kDefaultScoreFloor, g_rig->app.detect().scoreThreshold(), 1e-6);
    // WHEN the operator lowers it to 0.4 THEN the boxes below the horizon it asks for reach guidance
    DOUBLES_EQUAL(0.4, floorAfterSetting("CONF_GND", 0.4f), 1e-6);
    DOUBLES_EQUAL(0.4, g_rig->app.gnc().pipeline().confidenceGround(), 1e-6);
    // AND back over the floor, the default floor returns
    DOUBLES_EQUAL(fw::Int8DetectTask::kDefaultScoreFloor, floorAfterSetting("CONF_GND", 0.8f), 1e-6);
}

TEST(AppParams, LookThresholdBelowTheDecoderFloorLowersItToo) {
    // GIVEN CONF_MIN at 0.7 and CONF_LOOK at its 0.5, the detector at its default floor
    DOUBLES_EQUAL(0.5, g_rig->app.gnc().pipeline().confidenceLook(), 1e-6);
    DOUBLES_EQUAL(fw::Int8DetectTask::kDefaultScoreFloor, g_rig->app.detect().scoreThreshold(), 1e-6);
    // WHEN the operator lowers CONF_LOOK to 0.35 THEN the boxes it asks for reach guidance
    DOUBLES_EQUAL(0.35, floorAfterSetting("CONF_LOOK", 0.35f), 1e-6);
    DOUBLES_EQUAL(0.35, g_rig->app.gnc().pipeline().confidenceLook(), 1e-6);
    // AND CONF_LOOK 1 (leads off) leaves the floor to CONF_MIN and the default
    DOUBLES_EQUAL(fw::Int8DetectTask::kDefaultScoreFloor, floorAfterSetting("CONF_LOOK", 1.0f), 1e-6);
}
