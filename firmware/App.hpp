// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Status.hpp"
#include "firmware/Executive.hpp"
#include "firmware/config/AppCfg.hpp"
#include "firmware/detect/DetectionInTask.hpp"
#include "firmware/link/LinkSet.hpp"
#include "firmware/link/MavRxTask.hpp"
#include "firmware/link/MavTxTask.hpp"
#include "firmware/link/Outbox.hpp"
#include "firmware/link/ParamTx.hpp"
#include "firmware/params/GuidanceParamTable.hpp"
#include "firmware/tasks/CameraTask.hpp"
#include "firmware/tasks/Int8DetectTask.hpp"
#include "firmware/tasks/GncTask.hpp"
#include "firmware/tasks/HealthTask.hpp"
#include "guidance/Params.hpp"
#include "hal/Camera.hpp"
#include "hal/Clock.hpp"
#include "hal/SerialPort.hpp"
#include "hal/InferenceDevice.hpp"
#include "hal/UdpSocket.hpp"
#include "mavlink_gen/Signing.hpp"
#include "mavlink_gen/services/ParamServer.hpp"
#include "mavlink_gen/services/StatusText.hpp"

namespace fw {

// The devices the App runs on, chosen by a composition root (Pi, host, simulator, tests).
struct AppHal {
    hal::Clock& clock;
    hal::SerialPort& autopilot;
    hal::Camera& camera;
    hal::UdpSocket* detections = nullptr;  // external detector (the paper's UDP link), optional
    hal::SerialPort* ground_station = nullptr;  // a second MAVLink link (QGroundControl), optional
    mavlink_gen::services::FrameTap* tap = nullptr;  // sees every frame on every link (.tlog), optional
    hal::InferenceDevice* accelerator = nullptr;  // the NCS2 (OpenCV DNN, FP16), optional
};

// MAVLink 2 signing (px4-mavlink-facts §4.4): with a key, every frame kestrel sends is signed,
// and frames for kestrel are verified; `require` refuses unsigned ones too.
struct SigningConfig {
    bool enabled = false;
    mavlink_gen::SigningKey key;
    uint8_t link_id = 1;
    bool require = false;
    int64_t unix_minus_monotonic_us = 0;  // the signing clock is Unix time; ours is monotonic
};

struct AppConfig {
    guidance::Params guidance;
    uint8_t autopilot_sysid = 1;  // kestrel shares the vehicle's system id, as component 191
    SigningConfig signing;
    common::ConstByteSpan model_blob;  // empty: the embedded default model
};

// One row of `make budget`'s pool table.
struct PoolReport {
    const char* name;
    size_t capacity;
    size_t high_water;
    uint64_t refused;
};

// Owns every component and buffer as a member: constructing an App allocates nothing, and
// after init() nothing else may. Composition roots make it a static.
class App {
public:
    App(const AppHal& hal, const AppConfig& config) noexcept;

    // Sets up the parameter server on the configured values, so a composition root can load a
    // parameter file through it (checked, like a ground station's PARAM_SET) before init().
    [[nodiscard]] common::Status initParams() noexcept;
    // Validates the configuration and wires the schedule; kInvalid (logged, naming the bad
    // value) leaves the App refusing to run. Calls initParams() if the root did not.
    [[nodiscard]] common::Status init() noexcept;
    // One minor frame of the executive (sleeps to its deadline first).
    void runFrame() noexcept;
    // Net state from a parameter or a command; releasing the net turns tracking into avoidance.
    void setNet(bool has_net) noexcept {
        m_params.has_net = has_net;
        m_gnc.setNet(has_net);
    }
    mavlink_gen::services::ParamServer& paramServer() noexcept { return m_paramServer; }
    const mavlink_gen::services::ParamServer& paramServer() const noexcept { return m_paramServer; }

    const Executive& executive() const noexcept { return m_executive; }
    const MavRxTask& mavRx() const noexcept { return m_mavRx; }
    const CameraTask& camera() const noexcept { return m_camera; }
    const Int8DetectTask& detect() const noexcept { return m_detect; }
    const DetectionInTask& detectionsIn() const noexcept { return m_detectionsIn; }
    const GncTask& gnc() const noexcept { return m_gnc; }
    const HealthTask& health() const noexcept { return m_health; }
    const HeartbeatTask& heartbeat() const noexcept { return m_heartbeat; }
    const Outbox& outbox() const noexcept { return m_outbox; }
    const LinkSet& links() const noexcept { return m_links; }
    const mavlink_gen::services::AutopilotTracker& autopilot() const noexcept { return m_autopilot; }
    const mavlink_gen::services::CommandClient& commands() const noexcept { return m_commands; }

    static constexpr size_t kPoolCount = 10;
    size_t pools(PoolReport (&out)[kPoolCount]) const noexcept;

private:
    AppHal m_hal;
    AppConfig m_config;
    guidance::Params m_params;  // the live tunables: the parameter server edits them
    GuidanceParamTable m_paramTable;
    alignas(16) uint8_t m_frameBytes[cfg::kFrameBufferBytes]{};
    alignas(16) uint8_t m_arena[cfg::kInferenceArenaBytes]{};
    hal::FrameBuffer m_frame;
    // Link services and the queues between tasks.
    mavlink_gen::services::AutopilotTracker m_autopilot;
    mavlink_gen::services::VehicleState m_vehicle;
    mavlink_gen::services::CommandClient m_commands;
    mavlink_gen::Signer m_signer;
    mavlink_gen::Verifier m_verifier;
    Outbox m_outbox;
    LinkSet m_links;
    mavlink_gen::services::StatusTextQueue m_texts;
    mavlink_gen::services::ParamServer m_paramServer;
    ParamTx m_paramTx;
    DetectionBuffer m_detections;
    WindowHint m_window;  // guidance -> detector: where to look at full resolution
    // Tasks, in schedule order.
    MavRxTask m_mavRx;
    CameraTask m_camera;
    Int8DetectTask m_detect;
    DetectionInTask m_detectionsIn;
    GncTask m_gnc;
    HeartbeatTask m_heartbeat;
    MavTxTask m_mavTx;
    HealthTask m_health;
    Runnable* m_runnables[8]{};
    Executive m_executive;
    bool m_ready = false;
    bool m_paramsReady = false;
};

}  // namespace fw
