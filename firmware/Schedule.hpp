// SPDX-License-Identifier: MIT
#pragma once
#include "firmware/TaskTable.hpp"
#include "firmware/config/AppCfg.hpp"
#include "firmware/config/ExecutiveCfg.hpp"

namespace fw {

// THE schedule. Minor frame 10 ms (cfg::kMinorFramePeriodUs); a task runs in minor frame m when
// m % divisor == offset, in table order. Budgets are worst-case execution times on the Pi 3B+.
enum Slot : uint8_t { kSlotSerialRx, kSlotCamera, kSlotDetect, kSlotHealth, kSlotCount };

inline constexpr TaskRow kSchedule[] = {
    //  name        slot           div  off  budget_us
    {"serial_rx", kSlotSerialRx,   1,   0,   500},                  // 100 Hz: drain the UART
    {"camera",    kSlotCamera,     3,   0,  1500},                  // 33 Hz: newest frame
    {"detect",    kSlotDetect,     1,   0,  cfg::kDetectSliceUs},   // a slice every frame
    {"health",    kSlotHealth,   100,  99,   300},                  // 1 Hz: health line
};

inline constexpr uint32_t kMajorFrame = majorFrame(kSchedule);
static_assert(sizeof(kSchedule) / sizeof(kSchedule[0]) == kSlotCount, "one row per slot");
static_assert(offsetsValid(kSchedule), "every offset must be below its divisor");
static_assert(slotsValid(kSchedule), "every slot bound exactly once");
static_assert(budgetsFit(kSchedule, cfg::kMinorFramePeriodUs, cfg::kFrameBudgetPercent),
              "the budgets that can fall in one minor frame exceed 80 % of it");

}  // namespace fw
