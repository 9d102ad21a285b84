// SPDX-License-Identifier: MIT
// The firmware's App in the simulator's process, on a stepped clock: lockstep, deterministic.
#include <cstdio>

#include "firmware/App.hpp"
#include "firmware/Log.hpp"
#include "guidance/ModeTypes.hpp"
#include "hal/fake/BytePipe.hpp"
#include "hal/fake/DatagramPipe.hpp"
#include "hal/fake/SteppedClock.hpp"
#include "sim/scenario/FirmwareSide.hpp"

namespace sim::scenario {
namespace {

// With detections from outside, the firmware's own pixel path has nothing to look at.
class NoFrames final : public hal::Camera {
public:
    common::Status latest(hal::FrameBuffer&) noexcept override { return common::Status::kWouldBlock; }
};

void quietSink(fw::Severity, const char*, void*) {}
void stderrSink(fw::Severity s, const char* line, void*) { std::fprintf(stderr, "[fw %s] %s\n", fw::severityName(s), line); }

class InProcessFirmware final : public FirmwareSide {
public:
    InProcessFirmware(const Scenario& sc, const FirmwareOptions& o) : m_opt(o) {
        fw::setLogSink(o.quiet ? quietSink : stderrSink, nullptr);
        fw::AppConfig cfg;
        cfg.guidance.profile = o.profile == "paper" ? guidance::Profile::kPaper : guidance::Profile::kCorrected;
        cfg.guidance.has_net = sc.has_net;
        cfg.guidance.camera.mount_pitch_deg = static_cast<float>(sc.camera_pitch_deg);
        for (size_t c = 0; c < guidance::kClassCount; ++c) {
            // The simulated quadcopter seen level from the side: rotor-tip span wide, 0.28 span tall.
            const float span = c == 0 ? 0.25f : (c == 1 ? 0.35f : 0.6f);
            cfg.guidance.positioning.class_size[c] = {span, 0.28f * span};
        }
        // The simulated enemies tilt about 20 degrees at 10 m/s: their box height is mostly
        // tilt, so the range leans on the width (the span, at the head-on and crossing aspect).
        cfg.guidance.positioning.height_tilt_deg = 15.0f;
        // The oracle's 50 ms, plus on average half a 20 Hz guidance tick waiting for a frame.
        cfg.guidance.tracker.latency_s = 0.075f;
        m_app = std::make_unique<fw::App>(fw::AppHal{m_clock, m_link->endA(), m_camera, &m_detections->receiver()}, cfg);
    }
    ~InProcessFirmware() override {
        if (m_opt.print_budget) printBudget();
        fw::setLogSink(nullptr, nullptr);
    }
    bool init() { return m_app->init() == common::Status::kOk; }

    void toFirmware(const uint8_t* b, size_t n) override {
        size_t w = 0;
        (void)m_link->endB().write(common::ConstByteSpan(b, n), w);
    }
    void detections(const char* d, size_t n) override {
        (void)m_detections->sender().send(common::ConstByteSpan(reinterpret_cast<const uint8_t*>(d), n));
    }
    void runUntil(uint64_t, std::vector<uint8_t>& out) override {
        m_app->runFrame();  // sleeps (on the stepped clock) to the frame's deadline, runs the tasks
        uint8_t buf[4096];
        size_t n = 0;
        while (m_link->endB().read(common::ByteSpan(buf, sizeof buf), n) == common::Status::kOk && n > 0) {
            out.insert(out.end(), buf, buf + n);
        }
    }
    void setNet(bool has_net) override { m_app->setNet(has_net); }
    FirmwareView view() const override {
        FirmwareView v;
        v.gnc_state = guidance::stateName(m_app->gnc().pipeline().modes().state());
        const auto& t = m_app->gnc().pipeline().lastTarget();
        v.target_valid = t.valid;
        v.target_fresh = t.fresh;
        v.target_range_m = t.range_m;
        v.max_commanded_speed_mps = m_app->gnc().maxCommandedSpeedMps();
        v.setpoints_sent = m_app->gnc().setpointsSent();
        return v;
    }
    std::string describe() const override { return "in-process lockstep"; }

private:
    void printBudget() const {
        fw::PoolReport pools[fw::App::kPoolCount];
        const size_t n = m_app->pools(pools);
        std::printf("%-16s %10s %10s %8s\n", "pool", "capacity", "high_water", "refused");
        for (size_t i = 0; i < n; ++i) {
            std::printf("%-16s %10zu %10zu %8llu\n", pools[i].name, pools[i].capacity, pools[i].high_water,
                        static_cast<unsigned long long>(pools[i].refused));
        }
        std::printf("%-16s %10zu bytes (sizeof(fw::App): every buffer the firmware owns)\n", "app_total", sizeof(fw::App));
    }

    FirmwareOptions m_opt;
    hal::fake::SteppedClock m_clock{0};
    std::unique_ptr<hal::fake::BytePipe<65536>> m_link = std::make_unique<hal::fake::BytePipe<65536>>();
    std::unique_ptr<hal::fake::DatagramPipe<16, 1024>> m_detections = std::make_unique<hal::fake::DatagramPipe<16, 1024>>();
    NoFrames m_camera;
    std::unique_ptr<fw::App> m_app;
};

}  // namespace

std::unique_ptr<FirmwareSide> makeInProcessFirmware(const Scenario& sc, const FirmwareOptions& o, std::string& error) {
    auto f = std::make_unique<InProcessFirmware>(sc, o);
    if (!f->init()) {
        error = "the firmware refused its configuration (see its log with --verbose)";
        return nullptr;
    }
    return f;
}

}  // namespace sim::scenario
