// SPDX-License-Identifier: MIT
// A kestrel process on this host, reached over UDP the way PX4 SITL's offboard link reaches an
// API: the simulated PX4 sends to 14540 (kestrel --mavlink udpin:14540 answers the sender) and
// also to 14550 for a QGroundControl watching the flight. The runner is paced by the wall clock.
#include <time.h>

#include <cstdio>

#include "hal/linux/MonotonicClock.hpp"
#include "hal/linux/UdpLink.hpp"
#include "sim/scenario/FirmwareSide.hpp"

namespace sim::scenario {
namespace {

class RealtimeFirmware final : public FirmwareSide {
public:
    explicit RealtimeFirmware(const FirmwareOptions& o) : m_opt(o) {}

    bool open(std::string& error) {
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
    void toFirmware(const uint8_t* b, size_t n) override {
        // PX4 sends each frame as its own datagram; so do we, to kestrel and to the GCS port.
        (void)m_toFirmware.send(common::ConstByteSpan(b, n));
        (void)m_toGcs.send(common::ConstByteSpan(b, n));
    }
    void detections(const char* d, size_t n) override {
        (void)m_toDetections.send(common::ConstByteSpan(reinterpret_cast<const uint8_t*>(d), n));
    }
    void runUntil(uint64_t t_us, std::vector<uint8_t>& out) override {
        m_clock.sleepUntilUs(m_start_us + t_us);
        // kestrel's bound 14540 answers whoever sent to it last: this socket.
        uint8_t buf[2048];
        size_t n = 0;
        while (m_toFirmware.receive(common::ByteSpan(buf, sizeof buf), n) == common::Status::kOk && n > 0) {
            out.insert(out.end(), buf, buf + n);
        }
    }
    void setNet(bool) override {
        std::fprintf(stderr, "kestrel-sim: net change not sent to an external kestrel (use its parameter KST_HAS_NET)\n");
    }
    FirmwareView view() const override { return FirmwareView{}; }
    std::string describe() const override { return "kestrel process over UDP"; }

private:
    FirmwareOptions m_opt;
    hal::linux::MonotonicClock m_clock;
    hal::linux::UdpLink m_toFirmware;
    hal::linux::UdpLink m_toGcs;
    hal::linux::UdpLink m_toDetections;
    uint64_t m_start_us = 0;
};

}  // namespace

std::unique_ptr<FirmwareSide> makeRealtimeFirmware(const FirmwareOptions& o, std::string& error) {
    auto f = std::make_unique<RealtimeFirmware>(o);
    if (!f->open(error)) return nullptr;
    return f;
}

}  // namespace sim::scenario
