// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

namespace fw {

// kestrel's command line, parsed into plain values that point into argv (no allocation).
enum class LinkKind : uint8_t { kFake, kSerial, kUdpClient, kUdpServer };
enum class CameraKind : uint8_t { kFake, kV4l2, kVideo, kSim };
enum class AccelKind : uint8_t { kInt8, kNcs2 };

struct LinkSpec {
    LinkKind kind = LinkKind::kFake;
    const char* path_or_host = nullptr;  // serial device or UDP host
    uint32_t baud = 921600;              // serial only
    uint16_t port = 0;                   // UDP only
};

struct Options {
    LinkSpec mavlink;
    LinkSpec detections;                   // udpin:PORT for an external detector
    LinkSpec gcs;                          // a ground-station link (udp:HOST:PORT or udpin:PORT), or none
    bool has_gcs = false;
    const char* signing_key = nullptr;     // 32-byte key file (mode 0600 or tighter)
    bool signing_require = false;          // refuse unsigned frames for kestrel
    CameraKind camera = CameraKind::kFake;
    const char* camera_path = nullptr;     // v4l2 device, video file, or sim ring (nullptr: the default)
    AccelKind accel = AccelKind::kInt8;
    const char* params_file = nullptr;
    const char* model_onnx = nullptr;      // the model's ONNX for the NCS2 (default ./kestrel.onnx)
    const char* log_dir = nullptr;
    double duration_s = 0.0;               // 0: run until SIGINT/SIGTERM
    bool print_timing = false;             // timing table on exit
    const char* timing_report = nullptr;   // write the markdown timing report here
    bool print_budget = false;             // pool table on exit
    bool realtime_priority = false;        // SCHED_FIFO + mlockall
    bool help = false;
};

struct ParseResult {
    bool ok = false;
    char error[192] = "";
};

// Parses argv[1..argc). On failure `error` names the offending option or value.
ParseResult parseOptions(int argc, const char* const* argv, Options& out) noexcept;
// Parses "serial:/dev/serial0:921600", "udp:HOST:PORT", "udpin:PORT" or "fake".
bool parseLinkSpec(const char* text, LinkSpec& out) noexcept;

extern const char kUsage[];

}  // namespace fw
