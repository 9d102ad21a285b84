// SPDX-License-Identifier: MIT
#include "sim/scenario/TrajectoryPlot.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace sim::scenario {
namespace {

struct Axes {
    cv::Rect area;
    double x0, x1, y0, y1;  // data range
    cv::Point map(double x, double y) const {
        const double u = (x - x0) / (x1 - x0), v = (y - y0) / (y1 - y0);
        return cv::Point(area.x + static_cast<int>(u * area.width), area.y + area.height - static_cast<int>(v * area.height));
    }
};

cv::Scalar modeColour(const std::string& px4) {
    if (px4 == "OFFBOARD") return cv::Scalar(0, 140, 255);         // orange: kestrel flies
    if (px4 == "AUTO.MISSION") return cv::Scalar(200, 120, 20);    // blue: the mission
    return cv::Scalar(150, 60, 150);                               // purple: hold / other
}

void frame(cv::Mat& img, const Axes& a, const char* xlabel, const char* ylabel) {
    cv::rectangle(img, a.area, cv::Scalar(90, 90, 90), 1);
    char t[32];
    for (int i = 0; i <= 4; ++i) {
        const double x = a.x0 + (a.x1 - a.x0) * i / 4.0, y = a.y0 + (a.y1 - a.y0) * i / 4.0;
        std::snprintf(t, sizeof t, "%.0f", x);
        cv::putText(img, t, a.map(x, a.y0) + cv::Point(-10, 16), cv::FONT_HERSHEY_SIMPLEX, 0.38, cv::Scalar(60, 60, 60), 1);
        std::snprintf(t, sizeof t, "%.0f", y);
        cv::putText(img, t, a.map(a.x0, y) + cv::Point(-38, 4), cv::FONT_HERSHEY_SIMPLEX, 0.38, cv::Scalar(60, 60, 60), 1);
    }
    cv::putText(img, xlabel, cv::Point(a.area.x + a.area.width / 2 - 30, a.area.y + a.area.height + 34),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(30, 30, 30), 1);
    cv::putText(img, ylabel, cv::Point(a.area.x - 40, a.area.y - 8), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(30, 30, 30), 1);
}

// Equal scales on both axes, with a margin, around every point given.
Axes fit(cv::Rect area, const std::vector<cv::Point2d>& pts) {
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const auto& p : pts) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    if (x0 > x1) x0 = -10, x1 = 10, y0 = -10, y1 = 10;
    const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
    double half = 0.5 * std::max({x1 - x0, (y1 - y0) * area.width / area.height, 10.0}) * 1.1;
    const double half_y = half * area.height / area.width;
    return Axes{area, cx - half, cx + half, cy - half_y, cy + half_y};
}

}  // namespace

bool writeTrajectoryPlot(const std::string& path, const std::vector<TrajectorySample>& rows, const std::string& title) {
    cv::Mat img(900, 820, CV_8UC3, cv::Scalar(255, 255, 255));
    std::vector<cv::Point2d> top, side;
    for (const auto& r : rows) {
        top.emplace_back(r.ally_e, r.ally_n);
        top.emplace_back(r.enemy_e, r.enemy_n);
        side.emplace_back(r.ally_n, -r.ally_d);
        side.emplace_back(r.enemy_n, -r.enemy_d);
    }
    const Axes a_top = fit(cv::Rect(70, 50, 700, 520), top);
    // Side view: north along x on the top view's east scale would hide the climb; fit it alone.
    Axes a_side = fit(cv::Rect(70, 650, 700, 190), side);
    cv::putText(img, title, cv::Point(70, 30), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 1);
    frame(img, a_top, "east (m)", "north (m)");
    frame(img, a_side, "north (m)", "altitude (m)");
    size_t closest = 0;
    for (size_t i = 1; i < rows.size(); ++i) {
        const auto& p = rows[i - 1];
        const auto& r = rows[i];
        const cv::Scalar c = modeColour(r.px4_mode);
        cv::line(img, a_top.map(p.ally_e, p.ally_n), a_top.map(r.ally_e, r.ally_n), c, 2, cv::LINE_AA);
        cv::line(img, a_side.map(p.ally_n, -p.ally_d), a_side.map(r.ally_n, -r.ally_d), c, 2, cv::LINE_AA);
        if (std::isfinite(p.enemy_n) && std::isfinite(r.enemy_n)) {
            cv::line(img, a_top.map(p.enemy_e, p.enemy_n), a_top.map(r.enemy_e, r.enemy_n), cv::Scalar(40, 40, 220), 1, cv::LINE_AA);
            cv::line(img, a_side.map(p.enemy_n, -p.enemy_d), a_side.map(r.enemy_n, -r.enemy_d), cv::Scalar(40, 40, 220), 1, cv::LINE_AA);
        }
        if (std::isfinite(r.separation_m) && (!std::isfinite(rows[closest].separation_m) || r.separation_m < rows[closest].separation_m)) closest = i;
    }
    if (!rows.empty() && std::isfinite(rows[closest].separation_m)) {
        const auto& r = rows[closest];
        cv::circle(img, a_top.map(r.ally_e, r.ally_n), 6, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
        char t[64];
        std::snprintf(t, sizeof t, "closest %.1f m at %.1f s", r.separation_m, r.t_s);
        cv::putText(img, t, a_top.map(r.ally_e, r.ally_n) + cv::Point(10, -8), cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(0, 0, 0), 1);
    }
    const char* legend[] = {"mission", "kestrel (Offboard)", "hold / other", "enemy"};
    const cv::Scalar colours[] = {modeColour("AUTO.MISSION"), modeColour("OFFBOARD"), modeColour("HOLD"), cv::Scalar(40, 40, 220)};
    for (int i = 0; i < 4; ++i) {
        const cv::Point at(560, 70 + 18 * i);
        cv::line(img, at, at + cv::Point(24, 0), colours[i], 2);
        cv::putText(img, legend[i], at + cv::Point(30, 4), cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(30, 30, 30), 1);
    }
    return cv::imwrite(path, img);
}

}  // namespace sim::scenario
