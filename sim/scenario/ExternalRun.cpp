// SPDX-License-Identifier: MIT
#include "sim/scenario/ExternalRun.hpp"

#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "firmware/detect/DetectionDatagram.hpp"
#include "hal/linux/MonotonicClock.hpp"
#include "hal/linux/UdpLink.hpp"
#include "hal/sim/RingFile.hpp"
#include "sim/scenario/NetZone.hpp"
#include "sim/scenario/TrajectoryPlot.hpp"
#include "sim/scenario/WorldBuilder.hpp"

namespace sim::scenario {
namespace {

constexpr uint64_t kCameraPeriodUs = 33333;  // 30 Hz
constexpr double kFrameS = 0.01;

}  // namespace

ExternalSession::ExternalSession(const Scenario& sc, uint32_t seed, const ExternalLinks& links)
    : m_sc(sc),
      m_links(links),
      m_vehicle(links.telemetry),
      m_world(buildWorld(sc)),
      m_cam(render::CameraModel::piCameraV2(640, 480)),
      m_truth(m_cam, m_world),
      m_oracle(sc.oracle, seed, m_cam.width_px, m_cam.height_px),
      m_active(m_world.enemies.size(), false),
      m_caught(m_world.enemies.size(), false),
      m_end_us(static_cast<uint64_t>(sc.duration_s * 1e6)),
      m_netOn(sc.has_net) {
    if (links.frames) m_feed = std::make_unique<CameraFeed>(m_cam.width_px, m_cam.height_px, seed);
    m_m.scenario = sc.name;
    m_m.detector = links.frames ? "vision" : "oracle";
    m_m.profile = "external";  // guidance runs in a separate kestrel; its profile is its own
    m_m.seed = seed;
    m_m.has_net = sc.has_net;
    m_m.duration_s = sc.duration_s;
    m_m.vehicle = "external";
}

bool ExternalSession::step(uint64_t now_us) {
    m_vehicle.poll(now_us);
    if (!m_started) {
        if (!m_vehicle.hasPose()) return false;
        m_started = true;
        m_t0_us = now_us;
    }
    m_t_us = now_us - m_t0_us;
    const double t = static_cast<double>(m_t_us) * 1e-6;
    for (size_t i = 0; i < m_world.enemies.size(); ++i) {
        m_active[i] = !m_caught[i] && t >= m_sc.enemies[i].start_s && t <= m_sc.enemies[i].end_s;
    }
    m_pose = world::cameraPoseFromVehicle(m_vehicle.positionNed().cast<float>(), m_vehicle.attitude().cast<float>(),
                                          static_cast<float>(m_sc.camera_pitch_deg * M_PI / 180.0),
                                          m_vehicle.angularRateBody().cast<float>());
    if (m_t_us >= m_nextCamera_us) {
        m_nextCamera_us += kCameraPeriodUs;
        camera(t);
    }
    fw::DetectionFrame f;
    while (m_oracle.release(m_t_us, f)) {
        if (f.count > 0) m_m.last_detection_s = t;
        char text[1024];
        const size_t n = fw::formatDetectionDatagram(f, static_cast<uint32_t>(m_cam.width_px),
                                                     static_cast<uint32_t>(m_cam.height_px), text, sizeof text);
        if (m_links.detections != nullptr &&
            m_links.detections->send(common::ConstByteSpan(reinterpret_cast<const uint8_t*>(text), n)) == common::Status::kOk) {
            ++m_datagrams;
        }
    }
    // A real vehicle's net is kestrel's parameter (HAS_NET); the scenario's times only decide
    // which stretches count as avoidance.
    if (m_sc.net_release_s && !m_netReleased && t >= *m_sc.net_release_s) m_netReleased = true, m_netOn = false;
    if (m_sc.net_attach_s && !m_netOn && !m_netReleased && t >= *m_sc.net_attach_s) m_netOn = true, m_m.has_net = true;
    measure(t);
    return true;
}

void ExternalSession::camera(double t) {
    m_lastTruth = m_truth.compute(m_pose, t, m_active);
    ++m_cameraSeq;
    world::activeWorld(m_world, m_active, m_seen);  // gone and caught enemies are not drawn
    if (m_feed) m_links.frames(m_feed->render(m_pose, m_seen, t), m_t_us);
    else m_oracle.onFrame(m_t_us, m_cameraSeq, m_lastTruth);
}

void ExternalSession::measure(double t) {
    const NavState nav = m_vehicle.navState();
    if (m_vehicle.haveMode()) {
        if (!m_haveNav || nav != m_prevNav) m_m.timeline.push_back({t, navStateName(nav), "?"});
        if (nav == NavState::kOffboard && (!m_haveNav || m_prevNav != NavState::kOffboard)) ++m_m.offboard_entries;
        if (nav == NavState::kOffboard) m_m.time_in_offboard_s += kFrameS;
        m_haveNav = true;
        m_prevNav = nav;
    }
    const Eigen::Vector3d p_ally = m_vehicle.positionNed();
    double nearest = 1e9;
    int nearest_i = -1;
    bool any_in_net = false;
    for (size_t i = 0; i < m_world.enemies.size(); ++i) {
        if (!m_active[i]) continue;
        const Eigen::Vector3d pe = m_world.enemies[i].state(t).p_ned.cast<double>();
        const double d = (pe - p_ally).norm();
        if (d < nearest) nearest = d, nearest_i = static_cast<int>(i);
        if (m_netOn && inNetZone(m_vehicle.attitude().conjugate() * (pe - p_ally))) {
            any_in_net = true;
            if (m_captureSince >= 0 && t - m_captureSince >= kCaptureHoldS) {
                if (!m_m.captured) m_m.time_to_capture_s = m_captureSince;
                m_m.captured = true;
                m_caught[i] = true;
            }
        }
    }
    if (!any_in_net) m_captureSince = -1;
    else if (m_captureSince < 0) m_captureSince = t;
    if (nearest < m_m.min_range_any_m) m_m.min_range_any_m = nearest;
    if (!m_netOn && nearest < m_m.min_separation_m) {
        m_m.min_separation_m = nearest;
        m_m.min_separation_t_s = t;
    }
    if (m_t_us % 100000 < 10000) {
        TrajectorySample s{t, p_ally.x(), p_ally.y(), p_ally.z(), NAN, NAN, NAN, nearest_i >= 0 ? nearest : NAN,
                           m_vehicle.haveMode() ? navStateName(nav) : "?", "?", NAN};
        if (nearest_i >= 0) {
            const Eigen::Vector3f pe = m_world.enemies[static_cast<size_t>(nearest_i)].state(t).p_ned;
            s.enemy_n = pe.x(), s.enemy_e = pe.y(), s.enemy_d = pe.z();
        }
        m_samples.push_back(s);
    }
}

Metrics ExternalSession::finish() {
    m_m.collided = m_m.min_separation_m < m_m.collision_radius_m;
    if (m_oracle.reportable() > 0) m_m.detection_recall = static_cast<double>(m_oracle.truePositives()) / m_oracle.reportable();
    if (m_oracle.truePositives() + m_oracle.falsePositives() > 0) {
        m_m.detection_precision =
            static_cast<double>(m_oracle.truePositives()) / (m_oracle.truePositives() + m_oracle.falsePositives());
    }
    return m_m;
}

RunResult runExternalScenario(const Scenario& sc, const RunOptions& opt) {
    const auto wall0 = std::chrono::steady_clock::now();
    RunResult result;
    const uint32_t seed = opt.seed_given ? opt.seed : sc.seed;
    char* end = nullptr;
    const bool udpin = opt.external.rfind("udpin:", 0) == 0;
    const unsigned long port = udpin ? std::strtoul(opt.external.c_str() + 6, &end, 10) : 0;
    hal::linux::UdpLink telemetry, detections;
    if (!udpin || *end != '\0' || port == 0 || port > 65535 ||
        telemetry.openBound(static_cast<uint16_t>(port)) != common::Status::kOk) {
        result.verdicts.push_back({"external vehicle: cannot listen on " + opt.external + " " + telemetry.lastError(), false});
        return result;
    }
    hal::sim::RingFilePublisher ring;
    ExternalLinks links{telemetry, &detections, {}};
    if (opt.detector == "vision") {
        const std::string path = opt.camera_ring.empty() ? hal::sim::kDefaultRingPath : opt.camera_ring;
        if (ring.open(path.c_str(), 3, 640 * 480 * 2) != common::Status::kOk) {
            result.verdicts.push_back({std::string("camera ring: ") + ring.lastError(), false});
            return result;
        }
        links.frames = [&ring](const hal::sim::Image& img, uint64_t) { (void)ring.publish(img, hal::linux::MonotonicClock().nowUs()); };
        std::printf("kestrel-sim: camera frames on %s (kestrel --camera sim:%s)\n", path.c_str(), path.c_str());
    } else if (detections.openClient("127.0.0.1", 14600) != common::Status::kOk) {
        result.verdicts.push_back({std::string("detections: ") + detections.lastError(), false});
        return result;
    }
    std::printf("kestrel-sim: waiting for the autopilot's telemetry on %s\n", opt.external.c_str());
    std::fflush(stdout);
    ExternalSession session(sc, seed, links);
    hal::linux::MonotonicClock clock;
    const uint64_t start_us = clock.nowUs();
    uint64_t next_us = start_us;
    while (!session.done()) {
        next_us += 10000;
        clock.sleepUntilUs(next_us);
        if (!session.step(clock.nowUs()) && clock.nowUs() - start_us > 60000000u) {
            result.verdicts.push_back({"external vehicle: no ATTITUDE and position on " + opt.external + " within 60 s", false});
            return result;
        }
    }
    result.metrics = session.finish();
    result.verdicts = checkExpectations(sc, result.metrics);
    result.metrics.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (!opt.out_dir.empty()) {
        std::system(("mkdir -p '" + opt.out_dir + "'").c_str());
        const std::string metrics_path = opt.out_dir + "/metrics.json";
        if (FILE* f = std::fopen(metrics_path.c_str(), "w")) {
            const std::string j = result.metrics.toJson();
            std::fwrite(j.data(), 1, j.size(), f);
            std::fclose(f);
        }
        writeTrajectoryCsv(opt.out_dir + "/trajectory.csv", session.samples());
        writeTrajectoryPlot(opt.out_dir + "/trajectory.png", session.samples(), sc.name + " (external vehicle)");
        result.files = {metrics_path, opt.out_dir + "/trajectory.csv", opt.out_dir + "/trajectory.png"};
    }
    return result;
}

}  // namespace sim::scenario
