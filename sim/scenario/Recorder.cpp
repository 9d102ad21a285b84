// SPDX-License-Identifier: MIT
#include "sim/scenario/Recorder.hpp"

namespace sim::scenario {

bool TlogWriter::open(const std::string& path) {
    m_file = std::fopen(path.c_str(), "wb");
    m_sink.owner = this;
    return m_file != nullptr;
}

void TlogWriter::feed(int direction, const uint8_t* bytes, size_t n, uint64_t t_us) {
    if (m_file == nullptr) return;
    m_t_us = t_us;
    m_parsers[direction & 1].push(common::ConstByteSpan(bytes, n), m_sink);
}

void TlogWriter::write(const mavlink_gen::FrameView& f) {
    uint8_t ts[8];
    for (int i = 0; i < 8; ++i) ts[i] = static_cast<uint8_t>(m_t_us >> (8 * (7 - i)));
    std::fwrite(ts, 1, sizeof ts, m_file);
    std::fwrite(f.raw.data(), 1, f.raw.size(), m_file);
    ++m_frames;
}

void TlogWriter::close() {
    if (m_file != nullptr) std::fclose(m_file);
    m_file = nullptr;
}

bool writeTrajectoryCsv(const std::string& path, const std::vector<TrajectorySample>& rows) {
    FILE* f = std::fopen(path.c_str(), "w");
    if (f == nullptr) return false;
    std::fprintf(f, "t_s,ally_n,ally_e,ally_d,enemy_n,enemy_e,enemy_d,separation_m,px4_mode,gnc_state,cmd_speed_mps\n");
    for (const auto& r : rows) {
        std::fprintf(f, "%.2f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%s,%s,%.3f\n", r.t_s, r.ally_n, r.ally_e, r.ally_d,
                     r.enemy_n, r.enemy_e, r.enemy_d, r.separation_m, r.px4_mode.c_str(), r.gnc_state.c_str(),
                     r.cmd_speed_mps);
    }
    std::fclose(f);
    return true;
}

}  // namespace sim::scenario
