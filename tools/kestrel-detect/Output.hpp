// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "tools/kestrel-detect/Detector.hpp"

namespace kdetect {

// {"file": ..., "frame": n, "boxes": [{"x0","y0","x1","y1","score","class","range_m"}]};
// range_m is null where the box has no range.
std::string jsonLine(const std::string& file, long frame, const std::vector<Box>& boxes);

// Boxes, class, score and range drawn onto a BGR image.
void annotate(cv::Mat& bgr, const std::vector<Box>& boxes);

}  // namespace kdetect
