// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Status.hpp"
#include "firmware/Executive.hpp"
#include "firmware/config/AppCfg.hpp"
#include "firmware/tasks/CameraTask.hpp"
#include "firmware/tasks/DetectTask.hpp"
#include "firmware/tasks/HealthTask.hpp"
#include "firmware/tasks/SerialRxTask.hpp"
#include "hal/Camera.hpp"
#include "hal/Clock.hpp"
#include "hal/SerialPort.hpp"

namespace fw {

// The devices the App runs on, chosen by a composition root (Pi, host, simulator, tests).
struct AppHal {
    hal::Clock& clock;
    hal::SerialPort& autopilot;
    hal::Camera& camera;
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
    explicit App(const AppHal& hal) noexcept;

    // Validates and wires; the App refuses to run (kInvalid) if init() failed.
    [[nodiscard]] common::Status init() noexcept;
    // One minor frame of the executive (sleeps to its deadline first).
    void runFrame() noexcept;

    const Executive& executive() const noexcept { return m_executive; }
    const SerialRxTask& serialRx() const noexcept { return m_serialRx; }
    SerialRxTask& serialRx() noexcept { return m_serialRx; }
    const CameraTask& camera() const noexcept { return m_camera; }
    const DetectTask& detect() const noexcept { return m_detect; }
    const HealthTask& health() const noexcept { return m_health; }

    static constexpr size_t kPoolCount = 2;
    size_t pools(PoolReport (&out)[kPoolCount]) const noexcept;

private:
    AppHal m_hal;
    alignas(16) uint8_t m_frameBytes[cfg::kFrameBufferBytes]{};
    hal::FrameBuffer m_frame;
    SerialRxTask m_serialRx;
    CameraTask m_camera;
    DetectTask m_detect;
    HealthTask m_health;
    Runnable* m_runnables[4]{};
    Executive m_executive;
    bool m_ready = false;
};

}  // namespace fw
