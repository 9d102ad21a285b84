// SPDX-License-Identifier: MIT
#include "firmware/TimingReport.hpp"

#include <cstdio>

namespace fw {
namespace {

uint64_t costUs(const Executive& e, size_t j, bool use_measured) noexcept {
    return use_measured ? e.stats(j).max_us : e.row(j).budget_us;
}

bool dueIn(const TaskRow& r, uint32_t m) noexcept { return m % r.divisor == r.offset; }

struct Printer {
    LineSink sink;
    void* context;
    template <typename... Args>
    void operator()(const char* fmt, Args... args) const noexcept {
        char line[256];
        std::snprintf(line, sizeof line, fmt, args...);
        sink(line, context);
    }
    void operator()(const char* text) const noexcept { sink(text, context); }
};

unsigned long long ull(uint64_t v) noexcept { return static_cast<unsigned long long>(v); }

// One task's measurements in the table's column order; fmt decides console or markdown.
void printTaskRow(const Printer& p, const char* fmt, const Executive& e, size_t i) noexcept {
    const TaskRow& r = e.row(i);
    const TaskStats& s = e.stats(i);
    p(fmt, r.name, unsigned{r.divisor}, unsigned{r.offset}, static_cast<unsigned>(r.budget_us), ull(s.runs),
      static_cast<unsigned>(s.runs == 0 ? 0 : s.min_us), static_cast<unsigned>(s.meanUs()),
      static_cast<unsigned>(s.max_us), ull(s.overruns), ull(s.start_jitter.percentileUs(50)),
      ull(s.start_jitter.percentileUs(99)), ull(s.start_jitter.maxUs()));
}

}  // namespace

uint64_t responseTimeUs(const Executive& e, size_t i, bool use_measured) noexcept {
    uint64_t worst = 0;
    for (uint32_t m = 0; m < e.majorFrameLength(); ++m) {
        if (!dueIn(e.row(i), m)) continue;
        uint64_t sum = 0;
        for (size_t j = 0; j <= i; ++j) {
            if (dueIn(e.row(j), m)) sum += costUs(e, j, use_measured);
        }
        if (sum > worst) worst = sum;
    }
    return worst;
}

double utilisation(const Executive& e, bool use_measured) noexcept {
    double u = 0.0;
    for (size_t i = 0; i < e.taskCount(); ++i) {
        const double cost = use_measured ? static_cast<double>(e.stats(i).meanUs())
                                         : static_cast<double>(e.row(i).budget_us);
        u += cost / (static_cast<double>(e.row(i).divisor) * e.periodUs());
    }
    return u;
}

void writeTimingTable(const Executive& e, LineSink sink, void* context) noexcept {
    const Printer p{sink, context};
    p("%-11s %4s %3s %8s %9s %6s %6s %6s %8s %7s %7s %7s", "task", "div", "off", "budget_us", "runs",
      "min", "mean", "max", "overruns", "jit_p50", "jit_p99", "jit_max");
    for (size_t i = 0; i < e.taskCount(); ++i) {
        printTaskRow(p, "%-11s %4u %3u %8u %9llu %6u %6u %6u %8llu %7llu %7llu %7llu", e, i);
    }
    const uint64_t elapsed = e.elapsedUs();
    p("frames=%llu slips=%llu skipped=%llu load=%.1f%% (busy %llu us of %llu us)", ull(e.framesRun()),
      ull(e.frameSlips()), ull(e.framesSkipped()),
      elapsed == 0 ? 0.0 : 100.0 * static_cast<double>(e.busyUs()) / static_cast<double>(elapsed),
      ull(e.busyUs()), ull(elapsed));
}

void writeTimingMarkdown(const Executive& e, const char* run_label, LineSink sink, void* context) noexcept {
    const Printer p{sink, context};
    p("# Executive timing report");
    p("");
    p("Run: %s. Minor frame %u us, major frame %u minor frames. Times in microseconds, measured on", run_label,
      static_cast<unsigned>(e.periodUs()), static_cast<unsigned>(e.majorFrameLength()));
    p("the run's clock; jitter is a task's start time minus its frame's nominal start.");
    p("");
    p("## Per-task measurements");
    p("");
    p("| task | div | off | budget | runs | min | mean | max | overruns | jitter p50 | jitter p99 | jitter max |");
    p("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for (size_t i = 0; i < e.taskCount(); ++i) {
        printTaskRow(p, "| %s | %u | %u | %u | %llu | %u | %u | %u | %llu | %llu | %llu | %llu |", e, i);
    }
    p("");
    p("Frames run: %llu; frame slips: %llu; frames skipped by slips: %llu.", ull(e.framesRun()),
      ull(e.frameSlips()), ull(e.framesSkipped()));
    p("");
    p("## Utilisation");
    p("");
    p("- From budgets: %.1f %% of the CPU (sum of budget / (divisor x period)).", 100.0 * utilisation(e, false));
    p("- Measured: %.1f %% (mean execution times).", 100.0 * utilisation(e, true));
    p("");
    p("## Response-time analysis");
    p("");
    p("Tasks run to completion in table order inside a minor frame, so a task's worst-case response");
    p("time is the largest sum, over the minor frames where it is due, of the costs of the due tasks up");
    p("to and including it. It must not exceed the minor frame (%u us).", static_cast<unsigned>(e.periodUs()));
    p("");
    p("| task | WCRT from budgets | fits | WCRT from measured max | fits |");
    p("|---|---:|---|---:|---|");
    for (size_t i = 0; i < e.taskCount(); ++i) {
        const uint64_t b = responseTimeUs(e, i, false);
        const uint64_t m = responseTimeUs(e, i, true);
        p("| %s | %llu | %s | %llu | %s |", e.row(i).name, ull(b), b <= e.periodUs() ? "yes" : "NO", ull(m),
          m <= e.periodUs() ? "yes" : "NO");
    }
    p("");
    p("![start-jitter histogram](jitter.png)");
}

void writeJitterCsv(const Executive& e, LineSink sink, void* context) noexcept {
    const Printer p{sink, context};
    p("task,bin_start_us,count");
    for (size_t i = 0; i < e.taskCount(); ++i) {
        const JitterHistogram& h = e.stats(i).start_jitter;
        for (uint32_t b = 0; b <= JitterHistogram::kBins; ++b) {
            if (h.binCount(b) != 0) {
                p("%s,%u,%u", e.row(i).name, static_cast<unsigned>(b * JitterHistogram::kBinUs),
                  static_cast<unsigned>(h.binCount(b)));
            }
        }
    }
}

}  // namespace fw
