// SPDX-License-Identifier: MIT
// kestrel-sim --vehicle external, with the simulator's own PX4 model playing the real autopilot
// in this process: its telemetry crosses a datagram pipe or loopback UDP, as PX4 SITL's would.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "hal/fake/DatagramPipe.hpp"
#include "hal/linux/UdpLink.hpp"
#include "sim/scenario/ExternalRun.hpp"
#include "sim/scenario/ExternalVehicle.hpp"
#include "sim/scenario/GroundTruth.hpp"
#include "sim/scenario/Scenario.hpp"
#include "sim/scenario/WorldBuilder.hpp"
#include "sim/vehicle/Px4Vehicle.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

using namespace sim::scenario;

namespace {

Scenario headOn() {
    Scenario sc;
    std::string error;
    CHECK_TEXT(loadScenario("sim/scenarios/headon_04mps.yaml", sc, error), error.c_str());
    return sc;
}

// The simulator's vehicle as "the real PX4": the scenario's mission, from its start, at yaw_deg.
struct PlayedPx4 {
    sim::Px4Vehicle px4;
    static sim::Px4VehicleConfig configFor(const Scenario& sc) {
        sim::Px4VehicleConfig c;
        c.cruise_speed_mps = sc.cruise_speed_mps;
        return c;
    }
    explicit PlayedPx4(const Scenario& sc, double yaw_deg, hal::UdpSocket& out) : px4(configFor(sc)) {
        std::vector<sim::MissionItem> mission;
        for (const auto& p : sc.mission_ned_m) mission.push_back({sim::MissionItem::Kind::kWaypoint, p});
        px4.setMission(mission);
        px4.startInMission(sc.ally_start_ned_m, yaw_deg * M_PI / 180.0);
        // One datagram per MAVLink frame, as PX4 sends them.
        px4.addLink([&out](const uint8_t* b, size_t n) { (void)out.send(common::ConstByteSpan(b, n)); });
    }
};

double angleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b); }

}  // namespace

TEST_GROUP(ExternalVehicle){};

TEST(ExternalVehicle, PoseAndModeFollowTheAutopilotsTelemetry) {
    // GIVEN the simulator's PX4 flying its mission, its telemetry through a datagram pipe
    hal::fake::DatagramPipe<64, 300> pipe;
    const Scenario sc = headOn();
    PlayedPx4 played(sc, 20.0, pipe.sender());
    ExternalVehicle ext(pipe.receiver());
    CHECK_FALSE(ext.hasPose());
    // WHEN it flies 3 s, the listener polling every 10 ms
    double worst_p = 0, worst_q = 0;
    for (uint64_t t = 0; t <= 3000000; t += 10000) {
        played.px4.advanceTo(t);
        ext.poll(t);
        if (t < 200000) continue;
        CHECK(ext.hasPose());
        worst_p = std::max(worst_p, (ext.positionNed() - played.px4.body().positionNed()).norm());
        worst_q = std::max(worst_q, angleBetween(ext.attitude(), played.px4.body().attitude()));
    }
    // THEN position and attitude track the vehicle within one telemetry period of motion
    CHECK_TEXT(worst_p < 0.25, std::to_string(worst_p).c_str());
    CHECK_TEXT(worst_q < 0.05, std::to_string(worst_q).c_str());
    CHECK((ext.velocityNed() - played.px4.body().velocityNed()).norm() < 0.3);
    // AND PX4's mode comes from its heartbeat
    CHECK(ext.haveMode());
    CHECK(ext.navState() == sim::NavState::kAutoMission);
    CHECK(ext.armed());
    CHECK(ext.attitudeMessages() >= 140);  // 50 Hz
    CHECK(ext.positionMessages() >= 85);   // 30 Hz
}

TEST(ExternalVehicle, GlobalPositionAloneIsTakenAboutTheFirstFix) {
    // GIVEN an autopilot that sends ATTITUDE and GLOBAL_POSITION_INT only
    hal::fake::DatagramPipe<64, 300> pipe;
    sim::Px4Vehicle px4;
    px4.setMission({{sim::MissionItem::Kind::kWaypoint, Eigen::Vector3d(100, 0, -20)}});
    px4.startInMission(Eigen::Vector3d(0, 0, -20), 0.0);
    px4.addLink([&](const uint8_t* b, size_t n) {
        const uint32_t msgid = b[0] == 0xFD ? (b[7] | (b[8] << 8) | (b[9] << 16)) : b[5];
        if (msgid != 32) (void)pipe.sender().send(common::ConstByteSpan(b, n));  // no LOCAL_POSITION_NED
    });
    ExternalVehicle ext(pipe.receiver());
    Eigen::Vector3d first = Eigen::Vector3d::Zero();
    for (uint64_t t = 0; t <= 2000000; t += 10000) {
        px4.advanceTo(t);
        ext.poll(t);
        if (t == 200000) first = px4.body().positionNed();
    }
    // THEN the pose is there, moved as the vehicle moved since its first fix, 20 m up
    CHECK(ext.hasPose());
    const Eigen::Vector3d moved = px4.body().positionNed() - first;
    CHECK(moved.x() > 4.0);
    CHECK(std::abs(ext.positionNed().x() - (moved.x() + (first.x() - 0.0))) < 1.5);
    CHECK(std::abs(ext.positionNed().z() - px4.body().positionNed().z()) < 0.05);
}

TEST_GROUP(ExternalSession){};

TEST(ExternalSession, GroundTruthIsRenderedFromTheExternalPoseAndDetectionsGoOut) {
    // GIVEN the head-on scenario, its ally flown by "PX4" over loopback UDP
    const Scenario sc = headOn();
    hal::linux::UdpLink listen, to_listener;
    CHECK(listen.openBound(0, "127.0.0.1") == common::Status::kOk);
    CHECK(to_listener.openClient("127.0.0.1", listen.localPort()) == common::Status::kOk);
    PlayedPx4 played(sc, sc.ally_yaw_deg, to_listener);
    hal::fake::DatagramPipe<8, 1024> kdet;
    ExternalSession session(sc, 5, ExternalLinks{listen, &kdet.sender(), {}});
    // AND, beside it, the truth from the vehicle's own pose
    const sim::world::World world = buildWorld(sc);
    GroundTruth direct(sim::render::CameraModel::piCameraV2(640, 480), world);
    const std::vector<bool> all(world.enemies.size(), true);
    // WHEN both run for 8 s (the enemy meets the ally at 8 s)
    uint32_t compared = 0, datagrams = 0, with_box = 0;
    double worst_px = 0, worst_steady_px = 0, min_range = 1e9;
    uint32_t frames_seen = 0;
    for (uint64_t t = 0; t <= 8000000; t += 10000) {
        played.px4.advanceTo(t);
        if (!session.step(t)) continue;
        const double ts = static_cast<double>(session.scenarioUs()) * 1e-6;
        const Eigen::Vector3d pe = world.enemies[0].state(ts).p_ned.cast<double>();
        min_range = std::min(min_range, (pe - played.px4.body().positionNed()).norm());
        uint8_t buf[1024];
        size_t n = 0;
        while (kdet.receiver().receive(common::ByteSpan(buf, sizeof buf), n) == common::Status::kOk) {
            ++datagrams;
            if (std::string(reinterpret_cast<char*>(buf), n).find("KDET1") == 0 && n > 40) ++with_box;
        }
        if (session.cameraFrames() == frames_seen) continue;
        frames_seen = session.cameraFrames();
        const auto pose = sim::world::cameraPoseFromVehicle(played.px4.body().positionNed().cast<float>(),
                                                           played.px4.body().attitude().cast<float>(),
                                                           static_cast<float>(sc.camera_pitch_deg * M_PI / 180.0));
        const auto truth = direct.compute(pose, ts, all);
        const auto& got = session.lastTruth();
        // Closer in, the telemetry's 33 ms of lag is more than a few pixels: compare from 5 m out.
        if (truth.empty() || got.empty() || !truth[0].visible || truth[0].range_m < 5.0f) continue;
        CHECK(got[0].visible);
        for (const double d : {got[0].x0_px - truth[0].x0_px, got[0].x1_px - truth[0].x1_px, got[0].y0_px - truth[0].y0_px,
                               got[0].y1_px - truth[0].y1_px}) {
            worst_px = std::max(worst_px, std::abs(d));
            if (ts >= 1.5) worst_steady_px = std::max(worst_steady_px, std::abs(d));
        }
        ++compared;
    }
    // THEN the session's truth box is where the vehicle's own pose puts the enemy, frame after frame
    CHECK_TEXT(compared >= 150, std::to_string(compared).c_str());  // in view from 1 s, 5 m away at 6.7 s
    // (to a fraction of a pixel once the start's pitch transient is over; during it, by the
    // attitude the vehicle turns through in one 20 ms ATTITUDE period)
    CHECK_TEXT(worst_steady_px < 1.0, std::to_string(worst_steady_px).c_str());
    CHECK_TEXT(worst_px < 15.0, std::to_string(worst_px).c_str());
    // AND the oracle's detections went out as KDET1 datagrams, with boxes
    CHECK(datagrams >= 200);
    CHECK(with_box >= 150);
    // AND the metrics measure the external vehicle
    const Metrics m = session.finish();
    STRCMP_EQUAL("external", m.vehicle.c_str());
    DOUBLES_EQUAL(min_range, m.min_range_any_m, 0.3);
    CHECK(m.detection_recall > 0.8);
    CHECK(!m.timeline.empty());
    STRCMP_EQUAL("AUTO.MISSION", m.timeline.front().px4_mode.c_str());
}

TEST(ExternalSession, AnAllyFacingAwayFromTheEnemySeesNothing) {
    // GIVEN the same scenario, but "PX4" holds the ally facing south, away from the enemy
    const Scenario sc = headOn();
    hal::fake::DatagramPipe<64, 300> pipe;
    Scenario south = sc;
    south.mission_ned_m = {sc.ally_start_ned_m};  // hold there
    PlayedPx4 played(south, sc.ally_yaw_deg + 180.0, pipe.sender());
    hal::fake::DatagramPipe<8, 1024> kdet;
    ExternalSession session(sc, 5, ExternalLinks{pipe.receiver(), &kdet.sender(), {}});
    // WHEN it runs while the enemy closes in from ahead of the scenario's heading
    uint32_t visible = 0, frames_seen = 0;
    for (uint64_t t = 0; t <= 6000000; t += 10000) {
        played.px4.advanceTo(t);
        session.step(t);
        uint8_t buf[1024];
        size_t n = 0;
        while (kdet.receiver().receive(common::ByteSpan(buf, sizeof buf), n) == common::Status::kOk) {}
        if (session.cameraFrames() == frames_seen) continue;
        frames_seen = session.cameraFrames();
        for (const TruthBox& b : session.lastTruth()) visible += b.visible ? 1 : 0;
    }
    // THEN the camera, looking where the external vehicle looks, never has the enemy in view
    CHECK(frames_seen >= 150);
    LONGS_EQUAL(0, visible);
    CHECK(session.vehicle().attitude().toRotationMatrix().col(0).x() < -0.9);  // body x points south
}
