// SPDX-License-Identifier: MIT
#include "tools/calibrate/RangePairs.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "guidance/CameraModel.hpp"

namespace calibrate {

bool readPairs(const std::string& path, std::vector<Pair>& out, std::string& error) {
    std::ifstream in(path);
    if (!in) return error = "cannot open " + path, false;
    std::string line;
    std::getline(in, line);
    const char* want[] = {"image_w_px", "image_h_px", "x0_px", "y0_px", "x1_px", "y1_px", "class", "range_m",
                          "seq", "t_s", "cam_n_m", "cam_e_m", "cam_d_m"};
    std::vector<std::string> head;
    for (std::stringstream s(line); std::getline(s, line, ',');) head.push_back(line);
    int col[13];
    for (int k = 0; k < 13; ++k) {
        const auto it = std::find(head.begin(), head.end(), want[k]);
        if (it == head.end() && k < 8) return error = path + ":1: header lacks " + want[k], false;
        col[k] = it == head.end() ? -1 : static_cast<int>(it - head.begin());
    }
    for (size_t n = 2; std::getline(in, line); ++n) {
        if (line.empty()) continue;
        std::vector<double> f;
        for (std::stringstream s(line); std::getline(s, line, ',');) f.push_back(std::atof(line.c_str()));
        if (f.size() != head.size()) return error = path + ":" + std::to_string(n) + ": wrong field count", false;
        auto at = [&](int k) { return static_cast<float>(f[static_cast<size_t>(col[k])]); };
        Pair p{at(0), at(1), at(2), at(3), at(4), at(5), at(7), static_cast<int>(at(6))};
        if (col[8] >= 0) p.seq = static_cast<int>(at(8)), p.t_s = at(9), p.n_m = at(10), p.e_m = at(11), p.d_m = at(12);
        out.push_back(p);
    }
    return true;
}

guidance::BoxDetection boxOf(const Pair& p) {
    guidance::BoxDetection b;
    b.class_id = static_cast<uint8_t>(p.cls);
    b.confidence = 1.0f;
    b.x_min = p.x0 / p.w, b.x_max = p.x1 / p.w, b.y_min = p.y0 / p.h, b.y_max = p.y1 / p.h;
    return b;
}

guidance::CameraMeasurement positionPair(const Pair& p, const guidance::Params& prm) {
    guidance::CameraParams cp = prm.camera;
    cp.cx_px *= p.w / cp.width_px, cp.cy_px *= p.h / cp.height_px, cp.width_px = p.w, cp.height_px = p.h;
    return guidance::positionCorrected(boxOf(p), guidance::CameraModel(cp), prm.positioning);
}

}  // namespace calibrate
