// SPDX-License-Identifier: MIT
// kestrel-hal-probe: bench bring-up of the Linux backends on the Pi, before the full module runs.
//   kestrel-hal-probe camera /dev/video0 [seconds] [mjpeg]   format, frame rate, drops
//   kestrel-hal-probe serial /dev/ttyAMA0 921600 [seconds]   bytes and MAVLink v2 frame starts
// Exit status 0 when the device worked, 1 otherwise, so a bench script can gate on it.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "hal/linux/MonotonicClock.hpp"
#include "hal/linux/PosixV4l2Device.hpp"
#include "hal/linux/TermiosSerial.hpp"
#include "hal/linux/V4l2Camera.hpp"

namespace {

using common::Status;

constexpr uint64_t kPollPeriodUs = 5000;  // 200 Hz, faster than any camera we fly

uint64_t secondsArg(int argc, char** argv, int i, uint64_t fallback_s) {
    return argc > i ? std::strtoull(argv[i], nullptr, 10) : fallback_s;
}

int probeCamera(const char* path, uint64_t duration_s, bool mjpeg) {
    hal::linux::MonotonicClock clock;
    hal::linux::PosixV4l2Device dev;
    hal::linux::V4l2Camera cam(dev, clock);
    hal::linux::V4l2Config config;
    config.allow_mjpeg = mjpeg;
    const Status s = cam.open(path, config);
    if (s != Status::kOk) {
        std::fprintf(stderr, "camera: %s (%s)\n", cam.lastError(), common::statusName(s));
        return 1;
    }
    const hal::linux::V4l2Format& f = cam.format();
    std::printf("camera: %ux%u %s stride %u, %u buffers\n", f.width_px, f.height_px,
                f.compressed ? "MJPEG" : "YUYV", f.stride_bytes, cam.bufferCount());
    std::vector<uint8_t> storage(f.image_bytes);
    hal::FrameBuffer fb;
    fb.data = storage.data();
    fb.capacity = storage.size();
    const uint64_t t0_us = clock.nowUs();
    uint64_t next_us = t0_us;
    uint64_t first_us = 0;
    uint64_t last_us = 0;
    while (clock.nowUs() - t0_us < duration_s * 1000000u) {
        const Status r = cam.latest(fb);
        if (r == Status::kOk) {
            if (first_us == 0) first_us = fb.timestamp_us;
            last_us = fb.timestamp_us;
        } else if (r != Status::kWouldBlock) {
            std::fprintf(stderr, "camera: %s (%s)\n", cam.lastError(), common::statusName(r));
            return 1;
        }
        next_us += kPollPeriodUs;
        clock.sleepUntilUs(next_us);
    }
    const auto& c = cam.counters();
    const double span_s = static_cast<double>(last_us - first_us) / 1e6;
    std::printf("camera: %u delivered, %u superseded, %u driver drops, %u corrupt, %u errors, %.1f fps\n",
                c.delivered, c.superseded, c.driver_dropped, c.corrupt, c.io_errors,
                span_s > 0 ? (c.delivered - 1) / span_s : 0.0);
    return c.delivered > 0 ? 0 : 1;
}

int probeSerial(const char* path, uint32_t baud, uint64_t duration_s) {
    hal::linux::MonotonicClock clock;
    hal::linux::TermiosSerial port;
    const Status s = port.open(path, baud);
    if (s != Status::kOk) {
        std::fprintf(stderr, "serial: %s (%s)\n", port.lastError(), common::statusName(s));
        return 1;
    }
    uint8_t buf[512];
    uint32_t magic = 0;  // 0xFD starts a MAVLink v2 frame; a count near the frame rate means a live link
    const uint64_t t0_us = clock.nowUs();
    uint64_t next_us = t0_us;
    while (clock.nowUs() - t0_us < duration_s * 1000000u) {
        size_t n = 0;
        const Status r = port.read(common::ByteSpan(buf), n);
        if (r != Status::kOk && r != Status::kWouldBlock) {
            std::fprintf(stderr, "serial: %s (%s)\n", port.lastError(), common::statusName(r));
            return 1;
        }
        for (size_t i = 0; i < n; ++i) magic += buf[i] == 0xFD ? 1u : 0u;
        next_us += kPollPeriodUs;
        clock.sleepUntilUs(next_us);
    }
    std::printf("serial: %s at %u: %llu bytes in %llu s, %u MAVLink v2 start bytes, %u errors\n", path, baud,
                static_cast<unsigned long long>(port.counters().bytes_in), static_cast<unsigned long long>(duration_s),
                magic, port.counters().errors);
    return port.counters().bytes_in > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc >= 3 && std::strcmp(argv[1], "camera") == 0) {
        const bool mjpeg = argc > 4 && std::strcmp(argv[4], "mjpeg") == 0;
        return probeCamera(argv[2], secondsArg(argc, argv, 3, 3), mjpeg);
    }
    if (argc >= 4 && std::strcmp(argv[1], "serial") == 0) {
        const uint32_t baud = static_cast<uint32_t>(std::strtoul(argv[3], nullptr, 10));
        return probeSerial(argv[2], baud, secondsArg(argc, argv, 4, 3));
    }
    std::fprintf(stderr,
                 "usage: kestrel-hal-probe camera /dev/videoN [seconds] [mjpeg]\n"
                 "       kestrel-hal-probe serial /dev/ttyX baud [seconds]\n");
    return 2;
}
