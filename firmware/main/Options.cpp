// SPDX-License-Identifier: MIT
#include "firmware/main/Options.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace fw {

const char kUsage[] =
    "usage: kestrel [options]\n"
    "  --mavlink serial:DEV:BAUD | udp:HOST:PORT | udpin:PORT | fake\n"
    "                       autopilot link (default fake; Pixhawk TELEM2 is serial:/dev/serial0:921600)\n"
    "  --camera v4l2:DEV | video:FILE | sim[:PATH] | fake\n"
    "                       camera source (default fake; the Pi Camera V2 is v4l2:/dev/video0;\n"
    "                       sim reads kestrel-sim's rendered frames from its shared frame ring,\n"
    "                       default /dev/shm/kestrel-camera, docs/icd-sim-camera.md)\n"
    "  --accel int8 | ncs2  detector engine (default int8 on the CPU; ncs2 falls back to it when the\n"
    "                       stick is missing or fails in flight)\n"
    "  --model-onnx FILE    the detector's ONNX for the NCS2 (default ./kestrel.onnx)\n"
    "  --gcs udp:HOST:PORT | udpin:PORT\n"
    "                       a ground-station link (QGroundControl); kestrel routes between it and\n"
    "                       the autopilot like mavlink-router\n"
    "  --signing-key FILE   sign every frame kestrel sends (MAVLink 2 signing, 32-byte key file, 0600)\n"
    "  --signing-require    with a key: also refuse unsigned frames addressed to kestrel\n"
    "  --detections udpin:PORT\n"
    "                       also take detections from an external detector (docs/icd-detections.md)\n"
    "  --params FILE        parameter file (QGroundControl .params format)\n"
    "  --log DIR            directory for kestrel.log and kestrel.tlog (every frame on every link)\n"
    "  --duration-s S       stop after S seconds (default: run until SIGINT/SIGTERM)\n"
    "  --timing             print the executive's timing table on exit\n"
    "  --timing-report FILE write the markdown timing report (and FILE's .jitter.csv) on exit\n"
    "  --budget             print every static pool's capacity and high-water mark on exit\n"
    "  --realtime           SCHED_FIFO and mlockall (needs CAP_SYS_NICE / root)\n"
    "  --help               this text\n";

namespace {

bool parseUnsigned(const char* text, uint32_t max, uint32_t& out) noexcept {
    if (text == nullptr || *text == '\0') return false;
    char* end = nullptr;
    const unsigned long v = std::strtoul(text, &end, 10);
    if (*end != '\0' || text[0] == '-' || v > max) return false;
    out = static_cast<uint32_t>(v);
    return true;
}

// Splits "a:b" at the last ':' into a host/path part copied into a static slot and a number.
// Paths and hosts stay pointers into argv where possible; this copy exists because argv's
// text must be cut at the colon and argv itself is not ours to modify.
const char* copyPrefix(const char* text, size_t len) noexcept {
    static char slots[4][128];
    static unsigned next = 0;
    char* slot = slots[next++ % 4];
    if (len >= sizeof slots[0]) return nullptr;
    std::memcpy(slot, text, len);
    slot[len] = '\0';
    return slot;
}

bool startsWith(const char* text, const char* prefix) noexcept {
    return std::strncmp(text, prefix, std::strlen(prefix)) == 0;
}

bool fail(ParseResult& r, const char* fmt, const char* a, const char* b = "") noexcept {
    std::snprintf(r.error, sizeof r.error, fmt, a, b);
    r.ok = false;
    return false;
}

bool parseCamera(const char* v, Options& o) noexcept {
    if (std::strcmp(v, "fake") == 0) { o.camera = CameraKind::kFake; return true; }
    if (std::strcmp(v, "sim") == 0) { o.camera = CameraKind::kSim; o.camera_path = nullptr; return true; }
    if (startsWith(v, "sim:") && v[4] != '\0') { o.camera = CameraKind::kSim; o.camera_path = v + 4; return true; }
    if (startsWith(v, "v4l2:") && v[5] != '\0') { o.camera = CameraKind::kV4l2; o.camera_path = v + 5; return true; }
    if (startsWith(v, "video:") && v[6] != '\0') { o.camera = CameraKind::kVideo; o.camera_path = v + 6; return true; }
    return false;
}

bool parseDuration(const char* v, double& out) noexcept {
    char* end = nullptr;
    const double d = std::strtod(v, &end);
    if (end == v || *end != '\0' || !(d > 0.0) || d > 1.0e7) return false;
    out = d;
    return true;
}

}  // namespace

bool parseLinkSpec(const char* text, LinkSpec& out) noexcept {
    if (text == nullptr) return false;
    if (std::strcmp(text, "fake") == 0) { out = LinkSpec{}; return true; }
    uint32_t n = 0;
    if (startsWith(text, "udpin:")) {
        if (!parseUnsigned(text + 6, 65535, n) || n == 0) return false;
        out = LinkSpec{LinkKind::kUdpServer, nullptr, 0, static_cast<uint16_t>(n)};
        return true;
    }
    const bool serial = startsWith(text, "serial:");
    const bool udp = startsWith(text, "udp:");
    if (!serial && !udp) return false;
    const char* body = text + (serial ? 7 : 4);
    const char* colon = std::strrchr(body, ':');
    if (colon == nullptr || colon == body) return false;
    if (!parseUnsigned(colon + 1, serial ? 4000000u : 65535u, n) || n == 0) return false;
    const char* prefix = copyPrefix(body, static_cast<size_t>(colon - body));
    if (prefix == nullptr) return false;
    if (serial) out = LinkSpec{LinkKind::kSerial, prefix, n, 0};
    else out = LinkSpec{LinkKind::kUdpClient, prefix, 0, static_cast<uint16_t>(n)};
    return true;
}

ParseResult parseOptions(int argc, const char* const* argv, Options& o) noexcept {
    ParseResult r;
    for (int i = 1; i < argc; ++i) {
        const char* opt = argv[i];
        auto flag = [&](const char* name) { return std::strcmp(opt, name) == 0; };
        if (flag("--help") || flag("-h")) { o.help = true; continue; }
        if (flag("--timing")) { o.print_timing = true; continue; }
        if (flag("--budget")) { o.print_budget = true; continue; }
        if (flag("--realtime")) { o.realtime_priority = true; continue; }
        if (flag("--signing-require")) { o.signing_require = true; continue; }
        const bool takes_value = flag("--model-onnx") || flag("--mavlink") || flag("--detections") || flag("--gcs") || flag("--signing-key") || flag("--camera") || flag("--accel") ||
                                 flag("--params") || flag("--log") || flag("--duration-s") ||
                                 flag("--timing-report");
        if (!takes_value) {
            fail(r, "unknown option '%s'", opt);
            return r;
        }
        if (i + 1 >= argc || argv[i + 1][0] == '\0') {
            fail(r, "option '%s' needs a value", opt);
            return r;
        }
        const char* v = argv[++i];
        bool good = true;
        if (flag("--mavlink")) good = parseLinkSpec(v, o.mavlink);
        else if (flag("--camera")) good = parseCamera(v, o);
        else if (flag("--detections")) good = parseLinkSpec(v, o.detections) && o.detections.kind == LinkKind::kUdpServer;
        else if (flag("--gcs")) {
            good = parseLinkSpec(v, o.gcs) &&
                   (o.gcs.kind == LinkKind::kUdpClient || o.gcs.kind == LinkKind::kUdpServer);
            o.has_gcs = good;
        }
        else if (flag("--accel")) {
            good = std::strcmp(v, "int8") == 0 || std::strcmp(v, "ncs2") == 0;
            if (good) o.accel = std::strcmp(v, "ncs2") == 0 ? AccelKind::kNcs2 : AccelKind::kInt8;
        } else if (flag("--params")) o.params_file = v;
        else if (flag("--signing-key")) o.signing_key = v;
        else if (flag("--model-onnx")) o.model_onnx = v;
        else if (flag("--log")) o.log_dir = v;
        else if (flag("--timing-report")) o.timing_report = v;
        else if (flag("--duration-s")) good = parseDuration(v, o.duration_s);
        if (!good) {
            fail(r, "bad value '%s' for option '%s'", v, opt);
            return r;
        }
    }
    if (o.signing_require && o.signing_key == nullptr) {
        fail(r, "option '%s' needs --signing-key", "--signing-require");
        return r;
    }
    r.ok = true;
    return r;
}

}  // namespace fw
