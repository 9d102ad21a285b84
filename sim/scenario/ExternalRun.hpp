// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "hal/UdpSocket.hpp"
#include "hal/sim/Image.hpp"
#include "sim/scenario/CameraFeed.hpp"
#include "sim/scenario/ExternalVehicle.hpp"
#include "sim/scenario/GroundTruth.hpp"
#include "sim/scenario/Metrics.hpp"
#include "sim/scenario/Oracle.hpp"
#include "sim/scenario/Recorder.hpp"
#include "sim/scenario/Scenario.hpp"
#include "sim/scenario/Simulation.hpp"

namespace sim::scenario {

// Where an external-vehicle run talks: PX4's telemetry in; detections (the oracle's KDET1
// datagrams to kestrel) or rendered frames (vision: to the shared camera ring) out.
struct ExternalLinks {
    hal::UdpSocket& telemetry;
    hal::UdpSocket* detections = nullptr;
    std::function<void(const hal::sim::Image&, uint64_t t_us)> frames;  // set: --detector vision
};

// One scenario around an ally that a real autopilot flies (kestrel-sim --vehicle external):
// each step takes the newest pose from its telemetry, moves the scenario's enemies and birds,
// computes the camera's ground truth from that pose (and renders it for vision), feeds the
// detector and measures. The scenario's clock starts at the first pose. Steppable, so a test
// can play PX4 with the simulator's own vehicle in the same process.
class ExternalSession {
public:
    ExternalSession(const Scenario& sc, uint32_t seed, const ExternalLinks& links);

    // One 10 ms step at now_us (any monotonic clock). False while no pose has arrived yet.
    bool step(uint64_t now_us);
    bool started() const { return m_started; }
    bool done() const { return m_started && m_t_us > m_end_us; }
    Metrics finish();

    const ExternalVehicle& vehicle() const { return m_vehicle; }
    const world::CameraPose& cameraPose() const { return m_pose; }
    const std::vector<TruthBox>& lastTruth() const { return m_lastTruth; }
    uint32_t cameraFrames() const { return m_cameraSeq; }
    uint32_t datagramsSent() const { return m_datagrams; }
    uint64_t scenarioUs() const { return m_t_us; }
    const std::vector<TrajectorySample>& samples() const { return m_samples; }

private:
    void camera(double t_s);
    void measure(double t_s);

    const Scenario& m_sc;
    ExternalLinks m_links;
    ExternalVehicle m_vehicle;
    world::World m_world;
    world::World m_seen;  // m_world as the camera shows it now (active enemies only)
    render::CameraModel m_cam;
    GroundTruth m_truth;
    OracleDetector m_oracle;
    std::unique_ptr<CameraFeed> m_feed;
    Metrics m_m;
    std::vector<bool> m_active, m_caught;
    world::CameraPose m_pose;
    std::vector<TruthBox> m_lastTruth;
    std::vector<TrajectorySample> m_samples;
    bool m_started = false;
    uint64_t m_t0_us = 0, m_t_us = 0, m_end_us = 0, m_nextCamera_us = 0;
    uint32_t m_cameraSeq = 0, m_datagrams = 0;
    bool m_netOn = false, m_netReleased = false, m_haveNav = false;
    NavState m_prevNav = NavState::kPosctl;
    double m_captureSince = -1;
};

// kestrel-sim --vehicle external: the session on UDP (opt.external, "udpin:PORT"), paced by the
// monotonic clock, with the outputs written as for any run. Waits up to 60 s for a first pose.
RunResult runExternalScenario(const Scenario& sc, const RunOptions& opt);

}  // namespace sim::scenario
