// SPDX-License-Identifier: MIT
#pragma once
#include "firmware/TaskTable.hpp"
#include "firmware/config/AppCfg.hpp"
#include "firmware/config/ExecutiveCfg.hpp"

namespace fw {

// THE schedule. Minor frame 10 ms (cfg::kMinorFramePeriodUs); a task runs in minor frame m when
// m % divisor == offset, in table order. Budgets are worst-case execution times on the Pi 3B+.
enum Slot : uint8_t {
    kSlotMavRx, kSlotCamera, kSlotDetect, kSlotDetectionsIn, kSlotGnc, kSlotHeartbeat, kSlotMavTx, kSlotHealth,
    kSlotCount
};

inline constexpr TaskRow kSchedule[] = {
    //  name        slot                div  off  budget_us
    {"mav_rx",    kSlotMavRx,          1,   0,   600},                 // 100 Hz: links into the router
    {"camera",    kSlotCamera,         3,   0,  1000},                 // 33 Hz: newest frame
    {"detect",    kSlotDetect,         1,   0,  cfg::kDetectSliceUs + cfg::kDetectUnitAllowanceUs},  // int8 slice
    {"det_in",    kSlotDetectionsIn,   1,   0,   200},                 // external detector datagrams
    {"gnc",       kSlotGnc,            5,   1,   800},                 // 20 Hz: guidance and setpoints
    {"heartbeat", kSlotHeartbeat,    100,  50,   100},                 // 1 Hz
    {"mav_tx",    kSlotMavTx,          1,   0,   400},                 // retries, then the outbox out
    {"health",    kSlotHealth,       100,  99,   500},                 // 1 Hz: health line (formats and writes the log)
};

inline constexpr uint32_t kMajorFrame = majorFrame(kSchedule);
static_assert(sizeof(kSchedule) / sizeof(kSchedule[0]) == kSlotCount, "one row per slot");
static_assert(offsetsValid(kSchedule), "every offset must be below its divisor");
static_assert(slotsValid(kSchedule), "every slot bound exactly once");
static_assert(budgetsFit(kSchedule, cfg::kMinorFramePeriodUs, cfg::kFrameBudgetPercent),
              "the budgets that can fall in one minor frame exceed 80 % of it");

}  // namespace fw
