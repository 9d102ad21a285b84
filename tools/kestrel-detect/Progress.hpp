// SPDX-License-Identifier: MIT
#pragma once
#include <chrono>
#include <cstdio>

namespace kdetect {

// A one-line bar with the ETA on stderr, for inputs long enough to wait on (more than
// kMinItems); quiet otherwise, so short runs and their logs stay clean.
class Progress {
public:
    static constexpr long kMinItems = 20;

    explicit Progress(long total) : m_total(total), m_start(std::chrono::steady_clock::now()) {}
    ~Progress() {
        if (m_drawn) std::fputc('\n', stderr);
    }

    void step(long done) {
        if (m_total <= kMinItems) return;
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
        const double eta = done > 0 ? s / static_cast<double>(done) * static_cast<double>(m_total - done) : 0.0;
        const int width = 30, filled = static_cast<int>(width * done / m_total);
        std::fprintf(stderr, "\r[%.*s%*s] %ld/%ld  %.0f s left ", filled, "##############################",
                     width - filled, "", done, m_total, eta);
        m_drawn = true;
    }

    // Before another message, so it does not land in the middle of the bar.
    void breakLine() {
        if (m_drawn) std::fputc('\n', stderr);
        m_drawn = false;
    }

private:
    long m_total;
    std::chrono::steady_clock::time_point m_start;
    bool m_drawn = false;
};

}  // namespace kdetect
