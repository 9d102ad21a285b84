// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "mavlink_gen/Parser.hpp"

namespace sim::scenario {

// telemetry.tlog in QGroundControl's format: each frame preceded by its 8-byte big-endian
// microsecond timestamp. Both directions are cut into frames by their own parser, so a frame is
// written whole at the time its last byte crossed the link. Simulation time, not wall time:
// two runs of the same scenario give the same file.
class TlogWriter {
public:
    bool open(const std::string& path);
    void feed(int direction, const uint8_t* bytes, size_t n, uint64_t t_us);
    void close();
    uint32_t frames() const { return m_frames; }

private:
    struct Sink final : mavlink_gen::FrameSink {
        virtual ~Sink() = default;
        TlogWriter* owner = nullptr;
        void onFrame(const mavlink_gen::FrameView& f) noexcept override { owner->write(f); }
    };
    void write(const mavlink_gen::FrameView& f);
    FILE* m_file = nullptr;
    mavlink_gen::Parser m_parsers[2];
    Sink m_sink;
    uint64_t m_t_us = 0;
    uint32_t m_frames = 0;
};

// One row of trajectory.csv (10 Hz): what the plot needs.
struct TrajectorySample {
    double t_s;
    double ally_n, ally_e, ally_d;
    double enemy_n, enemy_e, enemy_d;  // nearest active enemy, NaN if none
    double separation_m;
    std::string px4_mode;
    std::string gnc_state;
    double cmd_speed_mps;
};

bool writeTrajectoryCsv(const std::string& path, const std::vector<TrajectorySample>& rows);

}  // namespace sim::scenario
