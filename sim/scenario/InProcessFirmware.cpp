// SPDX-License-Identifier: MIT
// The firmware's App in the simulator's process, on a stepped clock: lockstep, deterministic.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>

#include "firmware/App.hpp"
#include "firmware/Log.hpp"
#include "guidance/ModeTypes.hpp"
#include "hal/fake/BytePipe.hpp"
#include "hal/fake/DatagramPipe.hpp"
#include "hal/fake/SteppedClock.hpp"
#include "hal/params/ParamFile.hpp"
#include "hal/sim/FrameRing.hpp"
#include "hal/sim/SimCamera.hpp"
#include "sim/scenario/FirmwareSide.hpp"

namespace sim::scenario {
namespace {

// With detections from outside, the firmware's own pixel path has nothing to look at.
class NoFrames final : public hal::Camera {
public:
    common::Status latest(hal::FrameBuffer&) noexcept override { return common::Status::kWouldBlock; }
};

// The frame ring between the simulator's renderer and the App's camera: three VGA YUYV slots.
constexpr uint32_t kRingSlots = 3;
constexpr uint32_t kRingPayload = 640 * 480 * 2;

void quietSink(fw::Severity, const char*, void*) {}
void stderrSink(fw::Severity s, const char* line, void*) { std::fprintf(stderr, "[fw %s] %s\n", fw::severityName(s), line); }

class InProcessFirmware final : public FirmwareSide {
public:
    InProcessFirmware(const Scenario& sc, const FirmwareOptions& o, std::vector<uint8_t> model)
        : m_opt(o), m_model(std::move(model)) {
        fw::setLogSink(o.quiet ? quietSink : stderrSink, nullptr);
        fw::AppConfig cfg;
        cfg.model_blob = common::ConstByteSpan(m_model.data(), m_model.size());
        cfg.guidance.profile = o.profile == "paper" ? guidance::Profile::kPaper : guidance::Profile::kCorrected;
        cfg.guidance.has_net = sc.has_net;
        cfg.guidance.camera.mount_pitch_deg = static_cast<float>(sc.camera_pitch_deg);
        // The class table is the onboard default: the simulated quadcopters' rotor-tip span
        // wide and 0.28 span tall, tilting about 15 degrees (guidance/Params.hpp). A --params
        // file loaded before init() overrides any row of it, as it does on board.
        // The oracle's 50 ms from capture to the datagram (its frames carry no capture time;
        // guidance counts back from their arrival).
        cfg.guidance.tracker.latency_s = 0.05f;
        hal::Camera* camera = &m_camera;
        if (o.vision) {
            // In lockstep the engine finishes a frame within a minor frame or two of its capture.
            cfg.guidance.tracker.latency_s = 0.04f;
            m_ring.resize(hal::sim::ring::bytesFor(kRingSlots, kRingPayload));
            m_ringSource = std::make_unique<hal::sim::MemoryRingSource>(common::ConstByteSpan(m_ring.data(), m_ring.size()));
            m_simCamera = std::make_unique<hal::sim::SimCamera>(m_clock, *m_ringSource);
            camera = m_simCamera.get();
        }
        m_app = std::make_unique<fw::App>(fw::AppHal{m_clock, m_link->endA(), *camera, &m_detections->receiver()}, cfg);
    }
    ~InProcessFirmware() override {
        if (m_opt.print_budget) printBudget();
        fw::setLogSink(nullptr, nullptr);
    }
    // kestrel --params FILE's path: the firmware's loader through the parameter server's
    // checked set, before init(). A refused line keeps the simulator's value and is reported.
    bool loadParams(const std::string& path, ParamsReport& report, std::string& error) {
        if (m_app->initParams() != common::Status::kOk) {
            error = "the firmware's parameter table is unusable";
            return false;
        }
        const hal::params::ParamLoadResult r = hal::params::loadParamFile(path, m_app->paramServer());
        for (const hal::params::ParamFileError& e : r.errors) {
            // Line 0 is the file as a whole: not opened, or a read that failed part way.
            if (e.line == 0) {
                error = "cannot read the parameter file '" + path + "': " + e.message;
                return false;
            }
            report.lines.push_back("params: " + hal::params::describe(e, path));
            fw::logLine(fw::Severity::kWarning, "%s", report.lines.back().c_str());
        }
        report.applied = static_cast<uint32_t>(r.applied);
        report.refused = static_cast<uint32_t>(r.errors.size());
        report.lines.push_back("params: " + std::to_string(r.applied) + " values from " + path + " (" +
                               std::to_string(r.errors.size()) + " lines refused)");
        fw::logLine(fw::Severity::kInfo, "%s", report.lines.back().c_str());
        return true;
    }
    bool init() {
        if (m_app->init() != common::Status::kOk) return false;
        if (!m_opt.vision) return true;
        return m_writer.init(common::ByteSpan(m_ring.data(), m_ring.size()), kRingSlots, kRingPayload) ==
               common::Status::kOk;
    }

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
    void cameraFrame(const hal::sim::Image& image, uint64_t t_us) override {
        if (m_opt.vision) (void)m_writer.publish(image, t_us);
    }
    // The boxes the App's int8 detector published for its last frame, exactly as guidance got
    // them (birds and boxes a window cut left out), and the region of the frame it ran on.
    bool takeOnboardDetections(OnboardDetections& out) override {
        if (!m_opt.vision || m_app->detect().inferences() == m_inferencesSeen) return false;
        m_inferencesSeen = m_app->detect().inferences();
        const fw::DetectionFrame& f = m_app->detect().lastPublished();
        // The frame it ran on, as the detector recorded it: the camera's newest frame is another
        // one whenever the camera took a frame after that inference began.
        out.frame_sequence = f.sequence;
        constexpr float kW = 640.0f, kH = 480.0f;
        out.view = {f.view.u0 * kW, f.view.v0 * kH, f.view.u1 * kW, f.view.v1 * kH, 0.0f};
        out.boxes.clear();
        for (size_t i = 0; i < f.count; ++i) {
            const guidance::BoxDetection& b = f.boxes[i];
            out.boxes.push_back({b.x_min * kW, b.y_min * kH, b.x_max * kW, b.y_max * kH, b.confidence});
        }
        return true;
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
        v.tracks_reseeded = m_app->gnc().pipeline().tracker().reseeded();
        v.guidance_frames = m_app->gnc().pipeline().framesSeen();
        v.external_detections = m_app->detectionsIn().accepted();
        v.onboard_inferences = m_app->detect().inferences();
        v.camera_frames = m_app->camera().frames();
        v.camera_errors = m_app->camera().errors();
        return v;
    }
    std::string describe() const override { return m_opt.vision ? "in-process lockstep, vision" : "in-process lockstep"; }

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
    std::vector<uint8_t> m_model;  // --model FILE: the App reads it in place, so it lives as long
    std::vector<uint8_t> m_ring;
    hal::sim::FrameRingWriter m_writer;
    std::unique_ptr<hal::sim::MemoryRingSource> m_ringSource;
    std::unique_ptr<hal::sim::SimCamera> m_simCamera;
    uint32_t m_inferencesSeen = 0;
    std::unique_ptr<fw::App> m_app;
};

}  // namespace

std::unique_ptr<FirmwareSide> makeInProcessFirmware(const Scenario& sc, const FirmwareOptions& o, std::string& error,
                                                    ParamsReport* params_report) {
    std::vector<uint8_t> model;
    if (o.vision && !o.model_file.empty()) {
        std::ifstream f(o.model_file, std::ios::binary);
        if (!f) {
            error = "cannot read the model " + o.model_file;
            return nullptr;
        }
        model.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
    }
    auto f = std::make_unique<InProcessFirmware>(sc, o, std::move(model));
    ParamsReport report;
    if (!o.params_file.empty() && !f->loadParams(o.params_file, report, error)) return nullptr;
    if (params_report != nullptr) *params_report = report;
    if (!f->init()) {
        error = o.vision && !o.model_file.empty()
                    ? "the firmware refused its configuration or the model " + o.model_file + " (see --verbose)"
                    : "the firmware refused its configuration (see its log with --verbose)";
        return nullptr;
    }
    return f;
}

}  // namespace sim::scenario
