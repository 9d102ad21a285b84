// SPDX-License-Identifier: MIT
// The simulated vehicle against px4-mavlink-facts: §1 modes and acks, §2 Offboard rules,
// §3.4 setpoint frames, telemetry rates and the mission protocol.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "sim/vehicle/test/VehicleRig.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using sim::NavState;
using sim_test::VehicleRig;

namespace {
constexpr uint16_t kDoSetMode = 176, kArm = 400, kTakeoff = 22, kMissionStart = 300;
constexpr uint8_t kAccepted = 0, kTempRejected = 1, kDenied = 2, kUnsupported = 3;

std::vector<sim::MissionItem> squareMission() {
    using K = sim::MissionItem::Kind;
    return {{K::kWaypoint, {20, 0, -10}}, {K::kWaypoint, {20, 20, -10}}, {K::kWaypoint, {0, 20, -10}}};
}

bool sawText(const VehicleRig& rig, const char* needle) {
    for (const auto& st : rig.all<mavlink_gen::Statustext>()) {
        char text[51] = {};
        std::memcpy(text, st.text, 50);
        if (std::strstr(text, needle) != nullptr) return true;
    }
    return false;
}
}  // namespace

TEST_GROUP(Px4Vehicle) {
    VehicleRig rig;
    void airborneInMission() {
        rig.vehicle.setMission(squareMission());
        rig.vehicle.startInMission(Eigen::Vector3d(0, 0, -10), 0.0);
        rig.run(0.5);
    }
};

TEST(Px4Vehicle, HeartbeatIdentifiesPx4QuadAndMode) {
    airborneInMission();
    rig.frames.clear();
    rig.run(3.0);
    const auto hbs = rig.all<mavlink_gen::Heartbeat>();
    CHECK(hbs.size() >= 3 && hbs.size() <= 4);  // 1 Hz
    LONGS_EQUAL(12, hbs.back().autopilot);
    LONGS_EQUAL(2, hbs.back().type);
    LONGS_EQUAL(67371008, hbs.back().custom_mode);  // AUTO.MISSION
    LONGS_EQUAL(157, hbs.back().base_mode);
    LONGS_EQUAL(4, hbs.back().system_status);
    LONGS_EQUAL(3, hbs.back().mavlink_version);
}

TEST(Px4Vehicle, OffboardRefusedWithoutSetpointStream) {
    airborneInMission();
    const auto ack = rig.commandAndAck(kDoSetMode, 129, 6, 0);
    LONGS_EQUAL(kDoSetMode, ack.command);
    LONGS_EQUAL(kTempRejected, ack.result);
    CHECK(rig.vehicle.navState() == NavState::kAutoMission);
    LONGS_EQUAL(1, rig.vehicle.offboardRejections());
}

TEST(Px4Vehicle, OffboardAcceptedWithFreshSetpointRefusedWithStaleOne) {
    airborneInMission();
    rig.velocitySetpoint(1, 0, 0, 0);
    rig.run(1.1);  // the only setpoint is now older than COM_OF_LOSS_T
    LONGS_EQUAL(kTempRejected, rig.commandAndAck(kDoSetMode, 129, 6, 0).result);
    rig.velocitySetpoint(1, 0, 0, 0);
    rig.run(0.9);
    LONGS_EQUAL(kAccepted, rig.commandAndAck(kDoSetMode, 129, 6, 0).result);
    CHECK(rig.vehicle.navState() == NavState::kOffboard);
}

TEST(Px4Vehicle, OffboardIsJudgedOnTheLastHealthCheckNotOnTheNewestSetpoint) {
    // GIVEN commander's health checks at 10 Hz, at 0, 0.1, 0.2 ... s (phase 0)
    sim::Px4VehicleConfig cfg;
    cfg.seed = 0;  // phase 0
    VehicleRig r(cfg);
    r.vehicle.setMission(squareMission());
    r.vehicle.startInMission(Eigen::Vector3d(0, 0, -10), 0.0);
    r.run(0.425);  // the last check ran at 0.4 s, the next runs at 0.5 s
    // WHEN the first setpoint comes and Offboard is asked for 40 ms later
    r.velocitySetpoint(1, 0, 0, 0);
    r.run(0.04);
    // THEN it is refused: no check has seen the stream yet
    LONGS_EQUAL(kTempRejected, r.commandAndAck(kDoSetMode, 129, 6, 0).result);
    CHECK(r.vehicle.navState() == NavState::kAutoMission);
    // AND once a check has run with the stream fresh, the same request is taken
    r.velocitySetpoint(1, 0, 0, 0);
    r.run(0.05);
    LONGS_EQUAL(kAccepted, r.commandAndAck(kDoSetMode, 129, 6, 0).result);
    CHECK(r.vehicle.navState() == NavState::kOffboard);
    LONGS_EQUAL(1, r.vehicle.offboardRejections());
}

TEST(Px4Vehicle, FailsafeOneSecondAfterSetpointsStop) {
    airborneInMission();
    rig.stream(2, 0, 0, 0);
    LONGS_EQUAL(kAccepted, rig.commandAndAck(kDoSetMode, 129, 6, 0).result);
    rig.run(0.95);
    CHECK(rig.vehicle.navState() == NavState::kOffboard);
    rig.run(0.16);  // the first health check after COM_OF_LOSS_T, 10 Hz
    CHECK(rig.vehicle.navState() == NavState::kPosctl);  // COM_OBL_RC_ACT 0: Position mode
    CHECK_TRUE(rig.vehicle.failsafe());
    LONGS_EQUAL(1, rig.vehicle.offboardFailsafes());
    CHECK_TRUE(sawText(rig, "offboard signal lost"));
    rig.run(1.5);
    mavlink_gen::Heartbeat hb;
    CHECK_TRUE(rig.last(hb));
    LONGS_EQUAL(196608, hb.custom_mode);
    LONGS_EQUAL(5, hb.system_status);  // CRITICAL while the failsafe holds
}

TEST(Px4Vehicle, StreamingAt20HzKeepsOffboardAndIsFollowed) {
    airborneInMission();
    rig.stream(0, 3, 0, 1.5708f);
    LONGS_EQUAL(kAccepted, rig.commandAndAck(kDoSetMode, 129, 6, 0).result);
    for (int i = 0; i < 60; ++i) {
        rig.velocitySetpoint(0, 3, 0, 1.5708f);
        rig.run(0.05);
    }
    CHECK(rig.vehicle.navState() == NavState::kOffboard);
    DOUBLES_EQUAL(3.0, rig.vehicle.body().velocityNed().y(), 0.05);
    DOUBLES_EQUAL(0.0, rig.vehicle.body().velocityNed().x(), 0.05);
    DOUBLES_EQUAL(1.5708, rig.vehicle.body().yaw(), 0.01);
    // POSITION_TARGET_LOCAL_NED is streamed while in Offboard: the controller's setpoint, frame 1
    mavlink_gen::PositionTargetLocalNed t;
    CHECK_TRUE(rig.last(t));
    LONGS_EQUAL(1, t.coordinate_frame);
    DOUBLES_EQUAL(3.0, t.vy, 1e-6);
    CHECK(std::isnan(t.x));
    CHECK((t.type_mask & 1) != 0);
}

TEST(Px4Vehicle, AttitudeAnglesRebuildTheBodyAttitudeWhilePitchedAndRolled) {
    // GIVEN a vehicle heading 30 deg that is told to fly north-east from the hover, so that
    // it pitches and rolls at once while it accelerates
    rig.vehicle.setMission(squareMission());
    rig.vehicle.startInMission(Eigen::Vector3d(0, 0, -10), 0.5236);
    rig.run(0.5);
    rig.stream(1.3f, 4.8f, 0, 0.5236f);
    LONGS_EQUAL(kAccepted, rig.commandAndAck(kDoSetMode, 129, 6, 0).result);
    double worst_deg = 0, both_tilt_deg = 0;  // both: the smaller of |roll| and |pitch|
    for (int i = 0; i < 400; ++i) {
        if (i % 50 == 0) rig.velocitySetpoint(1.3f, 4.8f, 0, 0.5236f);
        const size_t before = rig.count(mavlink_gen::Attitude::kMsgId);
        rig.run(0.001);
        if (rig.count(mavlink_gen::Attitude::kMsgId) == before || i < 20 || i > 300) continue;
        // WHEN the ATTITUDE just sent is turned back into a rotation (ZYX, as a receiver does)
        mavlink_gen::Attitude a;
        CHECK_TRUE(rig.last(a));
        const Eigen::Quaterniond q_sent(Eigen::AngleAxisd(a.yaw, Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(a.pitch, Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(a.roll, Eigen::Vector3d::UnitX()));
        const double err_deg = q_sent.angularDistance(rig.vehicle.body().attitude()) * 180.0 / M_PI;
        worst_deg = std::max(worst_deg, err_deg);
        both_tilt_deg = std::max(both_tilt_deg, std::min(std::fabs(a.roll), std::fabs(a.pitch)) * 180.0 / M_PI);
    }
    // THEN it is the vehicle's own attitude, though both tilts were large
    CHECK(both_tilt_deg > 4.0);
    CHECK(worst_deg < 0.05);
}

TEST(Px4Vehicle, BodyFrameVelocityRotatedByHeadingOnly) {
    // GIVEN the vehicle heading east
    rig.vehicle.setMission(squareMission());
    rig.vehicle.startInMission(Eigen::Vector3d(0, 0, -10), M_PI / 2);
    // WHEN it is told 2 m/s forward in frame 8 (BODY_NED)
    rig.velocitySetpoint(2, 0, 0, 0, 8, 0x05C7);
    CHECK(rig.vehicle.offboardVelocitySetpoint().isApprox(Eigen::Vector3d(0, 2, 0), 1e-9));
}

TEST(Px4Vehicle, OtherFramesDroppedWithStatustextAndNoProofOfLife) {
    airborneInMission();
    rig.frames.clear();
    rig.velocitySetpoint(2, 0, 0, 0, 7);  // LOCAL_OFFSET_NED
    CHECK_TRUE(sawText(rig, "frame 7 unsupported"));
    LONGS_EQUAL(1, rig.vehicle.setpointsDropped());
    LONGS_EQUAL(kTempRejected, rig.commandAndAck(kDoSetMode, 129, 6, 0).result);
}

TEST(Px4Vehicle, VelocitySaturatedAtVehicleLimit) {
    airborneInMission();
    rig.velocitySetpoint(30, 0, 0, 0);
    DOUBLES_EQUAL(12.0, rig.vehicle.offboardVelocitySetpoint().x(), 1e-9);
}

TEST(Px4Vehicle, CommandAcksForArmTakeoffAndUnsupported) {
    rig.vehicle.placeOnGround(Eigen::Vector3d::Zero(), 0);
    LONGS_EQUAL(kDenied, rig.commandAndAck(kTakeoff).result);  // disarmed
    LONGS_EQUAL(kAccepted, rig.commandAndAck(kArm, 1).result);
    CHECK_TRUE(rig.vehicle.armed());
    LONGS_EQUAL(kAccepted, rig.commandAndAck(kTakeoff, 0, 0, 0, NAN).result);
    rig.run(4.0);
    CHECK(rig.vehicle.navState() == NavState::kAutoLoiter);
    DOUBLES_EQUAL(-2.5, rig.vehicle.body().positionNed().z(), 0.3);
    LONGS_EQUAL(kDenied, rig.commandAndAck(kArm, 0).result);  // disarm in the air
    LONGS_EQUAL(kUnsupported, rig.commandAndAck(12345).result);
    LONGS_EQUAL(kTempRejected, rig.commandAndAck(kDoSetMode, 129, 4, 1).result);  // AUTO.READY
    LONGS_EQUAL(kDenied, rig.commandAndAck(kMissionStart).result);  // no mission
}

TEST(Px4Vehicle, SetModeMessageIsAcknowledgedAsDoSetMode) {
    airborneInMission();
    rig.frames.clear();
    mavlink_gen::SetMode m;
    m.target_system = 1;
    m.base_mode = 157;
    m.custom_mode = sim::customMode(NavState::kAutoLoiter);
    rig.send(m);
    mavlink_gen::CommandAck ack;
    CHECK_TRUE(rig.last(ack));
    LONGS_EQUAL(kDoSetMode, ack.command);
    LONGS_EQUAL(kAccepted, ack.result);
    CHECK(rig.vehicle.navState() == NavState::kAutoLoiter);
}

TEST(Px4Vehicle, TelemetryRates) {
    airborneInMission();
    const uint64_t from = rig.vehicle.nowUs();
    rig.run(10.0);
    CHECK(rig.count(mavlink_gen::Attitude::kMsgId, from) >= 499);
    CHECK(rig.count(mavlink_gen::LocalPositionNed::kMsgId, from) >= 299);
    CHECK(rig.count(mavlink_gen::GlobalPositionInt::kMsgId, from) >= 99);
    CHECK(rig.count(mavlink_gen::ExtendedSysState::kMsgId, from) >= 19);
    CHECK(rig.count(mavlink_gen::SysStatus::kMsgId, from) >= 9);
    LONGS_EQUAL(0, rig.count(mavlink_gen::PositionTargetLocalNed::kMsgId, from));  // not in Offboard
}

TEST(Px4Vehicle, MissionUploadProtocolAndFlight) {
    rig.vehicle.placeOnGround(Eigen::Vector3d::Zero(), 0);
    mavlink_gen::MissionCount count;
    count.target_system = 1;
    count.target_component = 1;
    count.count = 2;
    rig.send(count);
    for (uint16_t seq = 0; seq < 2; ++seq) {
        mavlink_gen::MissionRequestInt req;
        CHECK_TRUE(rig.last(req));
        LONGS_EQUAL(seq, req.seq);
        mavlink_gen::MissionItemInt item;
        item.target_system = 1;
        item.seq = seq;
        item.frame = 1;  // LOCAL_NED, x/y in 1e-4 m
        item.command = seq == 0 ? 22 : 16;
        item.x = seq == 0 ? 0 : 100000;  // 10 m north
        item.y = 0;
        item.z = -5.0f;
        rig.send(item);
    }
    mavlink_gen::MissionAck ack;
    CHECK_TRUE(rig.last(ack));
    LONGS_EQUAL(0, ack.type);
    LONGS_EQUAL(2, rig.vehicle.mission().size());
    // MISSION_START arms and flies it
    LONGS_EQUAL(kAccepted, rig.commandAndAck(kMissionStart).result);
    rig.run(15.0);
    const auto reached = rig.all<mavlink_gen::MissionItemReached>();
    LONGS_EQUAL(2, reached.size());
    LONGS_EQUAL(1, reached.back().seq);
    DOUBLES_EQUAL(10.0, rig.vehicle.body().positionNed().x(), 1.0);
}
