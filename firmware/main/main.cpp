// SPDX-License-Identifier: MIT
// Composition root of the onboard program (Pi and host): picks the backends the command line
// names, builds the App on them, and runs the executive until told to stop. Everything here may
// allocate (option handling, opening devices); App::init() is the line after which nothing does.
#include <sched.h>
#include <sys/prctl.h>
#include <sys/mman.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>

#include "firmware/App.hpp"
#include "firmware/DatagramStream.hpp"
#include "firmware/Log.hpp"
#include "firmware/TimingReport.hpp"
#include "firmware/main/Accelerator.hpp"
#include "firmware/main/LogFile.hpp"
#include "firmware/main/Options.hpp"
#include "firmware/main/VideoCamera.hpp"
#include "hal/params/ParamFile.hpp"
#include "hal/tlog/TlogFile.hpp"
#include "tools/kestrel-mavlink/KeyFile.hpp"
#include "hal/params/ParamSaveStatic.hpp"
#include "hal/fake/BytePipe.hpp"
#include "hal/fake/PatternCamera.hpp"
#include "hal/linux/MonotonicClock.hpp"
#include "hal/linux/PosixV4l2Device.hpp"
#include "hal/linux/V4l2Camera.hpp"
#include "hal/linux/TermiosSerial.hpp"
#include "hal/linux/UdpLink.hpp"
#include "hal/sim/RingFile.hpp"
#include "hal/sim/SimCamera.hpp"
#include "vision/DefaultModel.hpp"
#include "vision/ModelLoader.hpp"

namespace {

std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop = true; }

enum Exit : int { kExitOk = 0, kExitUsage = 2, kExitDevice = 3, kExitInit = 4 };

// Backends live here as statics, as in any composition root; only the ones named are opened.
hal::linux::MonotonicClock g_clock;
hal::linux::TermiosSerial g_serial;
hal::linux::UdpLink g_udp;
hal::linux::UdpLink g_detections;
hal::linux::UdpLink g_gcsUdp;
fw::DatagramStream g_gcsStream{g_gcsUdp};
hal::tlog::TlogWriter g_tlog;
fw::DatagramStream g_udpStream{g_udp};
hal::fake::BytePipe<4096> g_fakeLink;
hal::fake::PatternCamera g_fakeCamera{g_clock, 640, 480, 33333};
hal::linux::PosixV4l2Device g_v4l2Device;
hal::linux::V4l2Camera g_v4l2Camera{g_v4l2Device, g_clock};

void printLine(const char* line, void* context) { std::fprintf(static_cast<FILE*>(context), "%s\n", line); }

hal::SerialPort* openLink(const fw::LinkSpec& spec) {
    common::Status s = common::Status::kOk;
    switch (spec.kind) {
        case fw::LinkKind::kFake: return &g_fakeLink.endA();
        case fw::LinkKind::kSerial:
            s = g_serial.open(spec.path_or_host, spec.baud);
            if (s == common::Status::kOk) return &g_serial;
            std::fprintf(stderr, "kestrel: cannot open serial %s at %u baud: %s\n", spec.path_or_host,
                         static_cast<unsigned>(spec.baud), g_serial.lastError());
            return nullptr;
        case fw::LinkKind::kUdpClient:
            s = g_udp.openClient(spec.path_or_host, spec.port);
            break;
        case fw::LinkKind::kUdpServer:
            s = g_udp.openBound(spec.port);
            break;
    }
    if (s == common::Status::kOk) return &g_udpStream;
    std::fprintf(stderr, "kestrel: cannot open UDP link: %s\n", g_udp.lastError());
    return nullptr;
}

hal::Camera* openCamera(const fw::Options& o) {
    switch (o.camera) {
        case fw::CameraKind::kFake: return &g_fakeCamera;
        case fw::CameraKind::kV4l2:
            if (g_v4l2Camera.open(o.camera_path, hal::linux::V4l2Config{}) == common::Status::kOk) return &g_v4l2Camera;
            std::fprintf(stderr, "kestrel: cannot open camera %s: %s\n", o.camera_path, g_v4l2Camera.lastError());
            return nullptr;
        case fw::CameraKind::kVideo: {
            char error[256];
            if (hal::Camera* c = kestrel_main::openVideoCamera(g_clock, o.camera_path, error, sizeof error)) return c;
            std::fprintf(stderr, "kestrel: cannot open camera: %s\n", error);
            return nullptr;
        }
        case fw::CameraKind::kSim: {
            // kestrel-sim may start before or after us, or restart: the camera reports no frame
            // until its ring appears and an error while it is silent, and finds it again.
            static hal::sim::RingFileSource source(o.camera_path != nullptr ? o.camera_path : hal::sim::kDefaultRingPath);
            static hal::sim::SimCamera camera(g_clock, source);
            fw::logLine(fw::Severity::kInfo, "camera: simulator frames from %s", source.path());
            return &camera;
        }
    }
    return nullptr;
}

void enterRealtime() {
    sched_param sp{};
    sp.sched_priority = 50;
    if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0) {
        std::fprintf(stderr, "kestrel: SCHED_FIFO not permitted (%s); running with normal priority\n",
                     std::strerror(errno));
    }
    if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
        std::fprintf(stderr, "kestrel: mlockall not permitted (%s); memory may be paged\n", std::strerror(errno));
    }
}

const char* linkName(fw::LinkKind k) {
    switch (k) {
        case fw::LinkKind::kFake: return "an unconnected in-memory link";
        case fw::LinkKind::kSerial: return "a serial autopilot link";
        case fw::LinkKind::kUdpClient:
        case fw::LinkKind::kUdpServer: return "a UDP autopilot link";
    }
    return "?";
}

bool writeReport(const fw::Executive& e, const fw::Options& opt, double seconds) {
    const char* path = opt.timing_report;
    FILE* md = std::fopen(path, "w");
    if (md == nullptr) {
        std::fprintf(stderr, "kestrel: cannot write %s: %s\n", path, std::strerror(errno));
        return false;
    }
    char label[192];
    std::snprintf(label, sizeof label, "kestrel (host build) on %s%s for %.1f s of the monotonic clock",
                  linkName(opt.mavlink.kind), opt.detections.kind == fw::LinkKind::kUdpServer ? " with UDP detections" : "",
                  seconds);
    fw::writeTimingMarkdown(e, label, printLine, md);
    std::fclose(md);
    char csv_path[512];
    std::snprintf(csv_path, sizeof csv_path, "%s.jitter.csv", path);
    FILE* csv = std::fopen(csv_path, "w");
    if (csv == nullptr) return false;
    fw::writeJitterCsv(e, printLine, csv);
    std::fclose(csv);
    return true;
}

// --params FILE: loaded through the server's checked set path before init; a bad line keeps
// that parameter's default and is reported by number. A missing file is created on first save.
bool loadParams(fw::App& app, const char* path) {
    const hal::params::ParamLoadResult r = hal::params::loadParamFile(path, app.paramServer());
    if (!r.opened) {
        fw::logLine(fw::Severity::kNotice, "params: %s not found; defaults in force, saved there on change", path);
        return true;
    }
    for (const auto& e : r.errors) fw::logLine(fw::Severity::kWarning, "params: %s", hal::params::describe(e, path).c_str());
    fw::logLine(fw::Severity::kInfo, "params: %zu values from %s (%zu lines refused)", r.applied, path, r.errors.size());
    return true;
}

// Saves the parameters after a ground station changed them, once the changes have settled for
// a second (a QGroundControl "load from file" sets dozens in a burst). The writer uses fixed
// buffers, so saving in flight allocates nothing.
struct ParamSaver {
    const char* path;
    uint32_t seen = 0;
    uint64_t changed_us = 0;
    void poll(mavlink_gen::services::ParamServer& server, uint64_t now_us) {
        if (path == nullptr || !server.dirty()) return;
        if (server.changeCount() != seen) {
            seen = server.changeCount();
            changed_us = now_us;
            return;
        }
        if (now_us - changed_us >= 1000000) save(server);
    }
    void flush(mavlink_gen::services::ParamServer& server) {
        if (path != nullptr && server.dirty()) save(server);
    }
    void save(mavlink_gen::services::ParamServer& server) {
        char error[256];
        const uint32_t count = server.changeCount();
        if (hal::params::saveParamFileStatic(path, server, error, sizeof error)) {
            server.markSaved(count);
            fw::logLine(fw::Severity::kInfo, "params: saved to %s", path);
        } else {
            fw::logLine(fw::Severity::kError, "params: %s", error);
            changed_us += 5000000;  // try again in a while, not every frame
        }
    }
};

}  // namespace

int main(int argc, char** argv) {
    fw::Options opt;
    const fw::ParseResult parsed = fw::parseOptions(argc, argv, opt);
    if (!parsed.ok) {
        std::fprintf(stderr, "kestrel: %s\n%s", parsed.error, fw::kUsage);
        return kExitUsage;
    }
    if (opt.help) {
        std::fputs(fw::kUsage, stdout);
        return kExitOk;
    }
    if (!kestrel_main::openLog(opt.log_dir)) return kExitDevice;
    fw::setLogSink(kestrel_main::logToStderrAndFile, nullptr);

    hal::SerialPort* link = openLink(opt.mavlink);
    hal::Camera* camera = openCamera(opt);
    if (link == nullptr || camera == nullptr) return kExitDevice;
    hal::InferenceDevice* accelerator = nullptr;
    if (opt.accel == fw::AccelKind::kNcs2) {
        char error[256];
        const char* onnx = opt.model_onnx != nullptr ? opt.model_onnx : "kestrel.onnx";
        // The NCS2 runs the flown (embedded) model's twin, so it takes that model's input.
        static vision::Model flown;
        vision::ErrorText why;
        if (vision::loadModel(vision::defaultModelBlob(), flown, why) != common::Status::kOk) {
            std::snprintf(error, sizeof error, "the embedded model does not load: %s", why.text());
        } else {
            const vision::Shape& in = flown.tensors[flown.inputTensor].shape;
            accelerator = kestrel_main::openNcs2(onnx, in.h, in.w, in.c, error, sizeof error);
        }
        if (accelerator == nullptr) fw::logLine(fw::Severity::kWarning, "accel: NCS2 not used (%s); running the int8 CPU engine", error);
        else fw::logLine(fw::Severity::kInfo, "accel: NCS2 (FP16) on %s", onnx);
    }

    fw::AppConfig config;  // guidance defaults: corrected profile, no net, 5 m/s limit
    timespec real{};
    clock_gettime(CLOCK_REALTIME, &real);
    const int64_t unix_minus_monotonic_us =
        static_cast<int64_t>(real.tv_sec) * 1000000 + real.tv_nsec / 1000 - static_cast<int64_t>(g_clock.nowUs());
    if (opt.signing_key != nullptr) {
        const kestrel_mavlink::KeyFileResult k = kestrel_mavlink::loadKeyFile(opt.signing_key, config.signing.key.bytes);
        if (k.status != common::Status::kOk) {
            std::fprintf(stderr, "kestrel: %s\n", k.message);
            return kExitDevice;
        }
        config.signing.enabled = true;
        config.signing.require = opt.signing_require;
        config.signing.unix_minus_monotonic_us = unix_minus_monotonic_us;
    }
    hal::UdpSocket* detections = nullptr;
    if (opt.detections.kind == fw::LinkKind::kUdpServer) {
        if (g_detections.openBound(opt.detections.port) != common::Status::kOk) {
            std::fprintf(stderr, "kestrel: cannot open the detections port: %s\n", g_detections.lastError());
            return kExitDevice;
        }
        detections = &g_detections;
    }
    hal::SerialPort* gcs = nullptr;
    if (opt.has_gcs) {
        const common::Status gs = opt.gcs.kind == fw::LinkKind::kUdpServer ? g_gcsUdp.openBound(opt.gcs.port)
                                                                             : g_gcsUdp.openClient(opt.gcs.path_or_host, opt.gcs.port);
        if (gs != common::Status::kOk) {
            std::fprintf(stderr, "kestrel: cannot open the ground-station link: %s\n", g_gcsUdp.lastError());
            return kExitDevice;
        }
        gcs = &g_gcsStream;
    }
    static hal::tlog::TlogTap* tap = nullptr;
    if (opt.log_dir != nullptr) {
        std::string error;
        if (!g_tlog.open(std::string(opt.log_dir) + "/kestrel.tlog", &error)) {
            std::fprintf(stderr, "kestrel: %s\n", error.c_str());
            return kExitDevice;
        }
        static hal::tlog::TlogTap t(g_tlog, unix_minus_monotonic_us);
        tap = &t;
    }
    static fw::App app(fw::AppHal{g_clock, *link, *camera, detections, gcs, tap, accelerator}, config);
    if (app.initParams() != common::Status::kOk) return kExitInit;
    if (opt.params_file != nullptr && !loadParams(app, opt.params_file)) return kExitInit;
    if (app.init() != common::Status::kOk) return kExitInit;
    // Linux's default 50 us timer slack would show up as start jitter on every frame.
    prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
    if (opt.realtime_priority) enterRealtime();
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);

    const uint64_t start_us = g_clock.nowUs();
    const uint64_t run_us = static_cast<uint64_t>(opt.duration_s * 1e6);
    ParamSaver saver{opt.params_file};
    while (!g_stop && (run_us == 0 || g_clock.nowUs() - start_us < run_us)) {
        app.runFrame();
        saver.poll(app.paramServer(), g_clock.nowUs());
    }
    saver.flush(app.paramServer());
    g_tlog.close();

    const double seconds = static_cast<double>(g_clock.nowUs() - start_us) / 1e6;
    if (opt.print_timing) fw::writeTimingTable(app.executive(), printLine, stdout);
    if (opt.print_budget) {
        fw::PoolReport pools[fw::App::kPoolCount];
        const size_t n = app.pools(pools);
        std::printf("%-16s %10s %10s %8s\n", "pool", "capacity", "high_water", "refused");
        for (size_t i = 0; i < n; ++i) {
            std::printf("%-16s %10zu %10zu %8llu\n", pools[i].name, pools[i].capacity, pools[i].high_water,
                        static_cast<unsigned long long>(pools[i].refused));
        }
    }
    if (opt.timing_report != nullptr && !writeReport(app.executive(), opt, seconds)) return kExitDevice;
    kestrel_main::closeLog();
    return kExitOk;
}
