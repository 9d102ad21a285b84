// SPDX-License-Identifier: MIT
// A kestrel process on this host, reached over UDP the way PX4 SITL's offboard link reaches an
// API: the simulated PX4 sends to 14540 (kestrel --mavlink udpin:14540 answers the sender) and
// also to 14550 for a QGroundControl watching the flight. The runner is paced by the wall clock.
#include <time.h>

#include <cstdio>

#include "hal/linux/MonotonicClock.hpp"
#include "hal/linux/PtyPair.hpp"
#include "hal/linux/UdpLink.hpp"
#include "hal/sim/RingFile.hpp"
#include "sim/scenario/FirmwareSide.hpp"

namespace sim::scenario {
namespace {

class RealtimeFirmware final : public FirmwareSide {
public:
    explicit RealtimeFirmware(const FirmwareOptions& o) : m_opt(o) {}

    bool open(std::string& error) {
        if (m_opt.vision) {
            const std::string path = m_opt.camera_ring.empty() ? hal::sim::kDefaultRingPath : m_opt.camera_ring;
            if (m_ring.open(path.c_str(), 3, 640 * 480 * 2) != common::Status::kOk) {
                error = std::string("camera ring: ") + m_ring.lastError();
                return false;
            }
            std::printf("kestrel-sim: camera frames on %s - kestrel reads them with --camera sim:%s\n", path.c_str(),
                        path.c_str());
            std::fflush(stdout);
        }
        if (m_opt.pty && !openPty(error)) return false;
        if (m_opt.pty) {
            if (m_toDetections.openClient(m_opt.host.c_str(), m_opt.detections_port) != common::Status::kOk) {
                error = std::string("UDP: ") + m_toDetections.lastError();
                return false;
            }
            m_start_us = m_clock.nowUs();
            return true;
        }
        if (m_toFirmware.openClient(m_opt.host.c_str(), m_opt.firmware_port) != common::Status::kOk ||
            m_toGcs.openClient(m_opt.host.c_str(), m_opt.gcs_port) != common::Status::kOk ||
            m_toDetections.openClient(m_opt.host.c_str(), m_opt.detections_port) != common::Status::kOk) {
            error = std::string("UDP: ") + m_toFirmware.lastError() + " " + m_toGcs.lastError() + " " +
                    m_toDetections.lastError();
            return false;
        }
        m_start_us = m_clock.nowUs();
        return true;
    }
    // The vehicle's end of a pseudo-terminal; kestrel opens the other as its serial port. The
    // scenario clock starts when kestrel's first byte arrives, so it can be started by hand.
    bool openPty(std::string& error) {
        if (m_pty.open(921600) != common::Status::kOk) {
            error = std::string("pty: ") + m_pty.lastError();
            return false;
        }
        std::printf("kestrel-sim: vehicle on %s - start: kestrel --mavlink serial:%s:921600 --detections udpin:%u\n",
                    m_pty.slavePath(), m_pty.slavePath(), static_cast<unsigned>(m_opt.detections_port));
        std::fflush(stdout);
        const uint64_t give_up = m_clock.nowUs() + static_cast<uint64_t>(m_opt.wait_for_firmware_s * 1e6);
        while (m_clock.nowUs() < give_up) {
            size_t n = 0;
            if (m_pty.master().read(common::ByteSpan(m_first, sizeof m_first), n) == common::Status::kOk && n > 0) {
                m_firstLen = n;
                return true;
            }
            m_clock.sleepUntilUs(m_clock.nowUs() + 10000);
        }
        error = "no byte from kestrel on " + std::string(m_pty.slavePath()) + " within the wait";
        return false;
    }

    void toFirmware(const uint8_t* b, size_t n) override {
        if (m_opt.pty) {
            size_t w = 0;
            (void)m_pty.master().write(common::ConstByteSpan(b, n), w);  // a full pty drops, as a UART would
            return;
        }
        // PX4 sends each frame as its own datagram; so do we, to kestrel and to the GCS port.
        (void)m_toFirmware.send(common::ConstByteSpan(b, n));
        (void)m_toGcs.send(common::ConstByteSpan(b, n));
    }
    void detections(const char* d, size_t n) override {
        (void)m_toDetections.send(common::ConstByteSpan(reinterpret_cast<const uint8_t*>(d), n));
    }
    void runUntil(uint64_t t_us, std::vector<uint8_t>& out) override {
        m_clock.sleepUntilUs(m_start_us + t_us);
        uint8_t buf[2048];
        size_t n = 0;
        if (m_opt.pty) {
            out.insert(out.end(), m_first, m_first + m_firstLen);
            m_firstLen = 0;
            while (m_pty.master().read(common::ByteSpan(buf, sizeof buf), n) == common::Status::kOk && n > 0) {
                out.insert(out.end(), buf, buf + n);
            }
            return;
        }
        // kestrel's bound 14540 answers whoever sent to it last: this socket.
        while (m_toFirmware.receive(common::ByteSpan(buf, sizeof buf), n) == common::Status::kOk && n > 0) {
            out.insert(out.end(), buf, buf + n);
        }
    }
    // Stamped on CLOCK_MONOTONIC, the clock kestrel runs on (docs/icd-sim-camera.md).
    void cameraFrame(const hal::sim::Image& image, uint64_t) override {
        if (m_opt.vision) (void)m_ring.publish(image, m_clock.nowUs());
    }
    void setNet(bool) override {
        std::fprintf(stderr, "kestrel-sim: net change not sent to an external kestrel (use its parameter KST_HAS_NET)\n");
    }
    FirmwareView view() const override { return FirmwareView{}; }
    std::string describe() const override {
        return std::string(m_opt.pty ? "kestrel process over a pty" : "kestrel process over UDP") +
               (m_opt.vision ? ", frames on the shared camera ring" : "");
    }

private:
    FirmwareOptions m_opt;
    hal::linux::MonotonicClock m_clock;
    hal::linux::UdpLink m_toFirmware;
    hal::linux::UdpLink m_toGcs;
    hal::linux::UdpLink m_toDetections;
    hal::linux::PtyPair m_pty;
    hal::sim::RingFilePublisher m_ring;
    uint8_t m_first[512]{};
    size_t m_firstLen = 0;
    uint64_t m_start_us = 0;
};

}  // namespace

std::unique_ptr<FirmwareSide> makeRealtimeFirmware(const FirmwareOptions& o, std::string& error) {
    auto f = std::make_unique<RealtimeFirmware>(o);
    if (!f->open(error)) return nullptr;
    return f;
}

}  // namespace sim::scenario
