// SPDX-License-Identifier: MIT
#include "tools/kestrel-detect/Output.hpp"

#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace kdetect {

namespace {
std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (const char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char esc[8];
            std::snprintf(esc, sizeof esc, "\\u%04x", c);
            out += esc;
        } else {
            out += c;
        }
    }
    return out + "\"";
}

std::string number(double v, const char* format = "%.2f") {
    char buf[32];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}
}  // namespace

std::string jsonLine(const std::string& file, long frame, const std::vector<Box>& boxes) {
    std::string s = "{\"file\": " + quoted(file) + ", \"frame\": " + std::to_string(frame) + ", \"boxes\": [";
    for (size_t i = 0; i < boxes.size(); ++i) {
        const Box& b = boxes[i];
        s += i ? ", " : "";
        s += "{\"x0\": " + number(b.x0) + ", \"y0\": " + number(b.y0) + ", \"x1\": " + number(b.x1) +
             ", \"y1\": " + number(b.y1) + ", \"score\": " + number(b.score, "%.4f") +
             ", \"class\": " + quoted(b.class_name) +
             ", \"range_m\": " + (b.range_m >= 0.0f ? number(b.range_m) : std::string("null")) + "}";
    }
    return s + "]}";
}

void annotate(cv::Mat& bgr, const std::vector<Box>& boxes) {
    for (const Box& b : boxes) {
        const cv::Scalar colour = b.class_name == "drone" ? cv::Scalar(0, 0, 255) : cv::Scalar(255, 160, 0);
        cv::rectangle(bgr, cv::Point(static_cast<int>(b.x0), static_cast<int>(b.y0)),
                      cv::Point(static_cast<int>(b.x1), static_cast<int>(b.y1)), colour, 2);
        std::string label = b.class_name + " " + number(b.score);
        if (b.range_m >= 0.0f) label += " " + number(b.range_m, "%.1f") + " m";
        cv::putText(bgr, label, cv::Point(static_cast<int>(b.x0), std::max(12, static_cast<int>(b.y0) - 4)),
                    cv::FONT_HERSHEY_SIMPLEX, 0.4, colour, 1);
    }
}

}  // namespace kdetect
