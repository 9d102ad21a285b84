// SPDX-License-Identifier: MIT
#include "sim/render/YoloLabel.hpp"

#include <cstdio>

namespace sim::render {

std::string yoloLine(const GroundTruth& g, const CameraModel& camera, int class_id) {
    if (!g.visible) return std::string();
    const double w = camera.width_px;
    const double h = camera.height_px;
    char line[96];
    std::snprintf(line, sizeof line, "%d %.6f %.6f %.6f %.6f", class_id, (g.x_px + 0.5 * g.w_px) / w,
                  (g.y_px + 0.5 * g.h_px) / h, g.w_px / w, g.h_px / h);
    return line;
}

}  // namespace sim::render
