// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hal/sim/Image.hpp"
#include "sim/scenario/ParamsReport.hpp"
#include "sim/scenario/Scenario.hpp"

namespace sim::scenario {

// What the simulator can see of the firmware beyond the MAVLink bytes (only in process).
struct FirmwareView {
    std::string gnc_state = "?";
    bool target_valid = false;
    bool target_fresh = false;
    double target_range_m = 0;
    double max_commanded_speed_mps = -1;  // -1: not visible
    uint32_t setpoints_sent = 0;
    int64_t tracks_reseeded = -1;      // tracks born again at their boxes' range; -1: not visible
    // Where guidance's detections came from, and the App's camera.
    uint32_t guidance_frames = 0;      // detector frames the guidance pipeline took in
    uint32_t external_detections = 0; // KDET1 datagrams the App accepted
    uint32_t onboard_inferences = 0;   // frames the App's own detector finished
    uint64_t camera_frames = 0;
    uint64_t camera_errors = 0;
};

// One frame's boxes from the firmware's own detector (in process only), in frame pixels.
struct OnboardDetections {
    uint32_t frame_sequence = 0;  // the camera frame the detector ran on
    struct Box {
        float x0_px, y0_px, x1_px, y1_px, score;
    };
    std::vector<Box> boxes;
    Box view{0.0f, 0.0f, 640.0f, 480.0f, 0.0f};  // the region it ran on (a window, or the frame)
};

// The firmware the vehicle talks to: the App in this process on a stepped clock (lockstep), or
// a separate kestrel process over UDP in real time. The runner drives both the same way.
class FirmwareSide {
public:
    virtual ~FirmwareSide() = default;
    // Bytes from the vehicle to the firmware's autopilot port.
    virtual void toFirmware(const uint8_t* bytes, size_t n) = 0;
    // One detection datagram for the firmware's detection port.
    virtual void detections(const char* datagram, size_t n) = 0;
    // Lets the firmware run up to t_us (lockstep: one minor frame; real time: sleeps to t_us)
    // and returns what it sent the vehicle.
    virtual void runUntil(uint64_t t_us, std::vector<uint8_t>& from_firmware) = 0;
    // One rendered camera frame for the firmware's vision pipeline (--detector vision).
    virtual void cameraFrame(const hal::sim::Image& image, uint64_t t_us) = 0;
    // What the firmware's own detector reported since the last call, where that is visible.
    virtual bool takeOnboardDetections(OnboardDetections&) { return false; }
    virtual void setNet(bool has_net) = 0;
    virtual FirmwareView view() const = 0;
    virtual std::string describe() const = 0;
};

struct FirmwareOptions {
    std::string profile = "corrected";
    bool quiet = true;
    bool print_budget = false;
    // Real time: UDP endpoints of the kestrel process (PX4 SITL's offboard layout).
    std::string host = "127.0.0.1";
    uint16_t firmware_port = 14540;     // the simulated PX4 sends here (kestrel --mavlink udpin:14540)
    uint16_t gcs_port = 14550;          // and also to a QGroundControl on this host
    uint16_t detections_port = 14600;   // kestrel --detections udpin:14600
    bool pty = false;                   // the vehicle on a pseudo-terminal instead of UDP: kestrel opens
                                        // it as a serial port, so its termios backend is exercised
    double wait_for_firmware_s = 30.0;  // pty: how long to wait for kestrel's first byte
    // --detector vision: rendered frames go to the firmware's camera (in process: a ring in
    // memory; real time: the shared ring file kestrel --camera sim:PATH reads).
    bool vision = false;
    std::string model_file;             // in process: a .kmodel for the App (empty: the embedded one)
    std::string camera_ring;            // real time: the ring file (default hal::sim::kDefaultRingPath)
    // In process: a QGroundControl .params file loaded through the firmware's own loader over
    // the simulator's table (empty: none). Real time: kestrel loads its own (kestrel --params).
    std::string params_file;
};

// nullptr with `error` set when the firmware cannot start (bad parameters, ports in use, a
// params file that cannot be read). `params_report` receives what loading o.params_file said.
std::unique_ptr<FirmwareSide> makeInProcessFirmware(const Scenario& sc, const FirmwareOptions& o, std::string& error,
                                                    ParamsReport* params_report = nullptr);
std::unique_ptr<FirmwareSide> makeRealtimeFirmware(const FirmwareOptions& o, std::string& error);

}  // namespace sim::scenario
