// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/Runnable.hpp"

namespace fw {

class App;

// 1 Hz: one health line (executive load, slips, camera and link counters, last scan result),
// so a person watching the log sees the module is alive and what it is struggling with.
class HealthTask final : public Runnable {
public:
    explicit HealthTask(const App& app) noexcept : m_app(app) {}
    void run(const Tick& tick) noexcept override;
    uint64_t reports() const noexcept { return m_reports; }

private:
    const App& m_app;
    uint64_t m_reports = 0;
};

}  // namespace fw
