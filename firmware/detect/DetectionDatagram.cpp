// SPDX-License-Identifier: MIT
#include "firmware/detect/DetectionDatagram.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace fw {
namespace {

constexpr size_t kMaxDatagram = 1024;

// A cursor over NUL-terminated text that reads whitespace-separated numbers.
struct Cursor {
    const char* p;
    bool number(double& v) noexcept {
        while (*p == ' ' || *p == '\t') ++p;
        char* end = nullptr;
        v = std::strtod(p, &end);
        if (end == p || !std::isfinite(v)) return false;
        p = end;
        return true;
    }
    bool lineEnd() noexcept {
        while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
        if (*p == '\n') {
            ++p;
            return true;
        }
        return *p == '\0';
    }
};

bool integral(double v, double lo, double hi) noexcept { return v >= lo && v <= hi && std::floor(v) == v; }

}  // namespace

const char* datagramErrorName(DatagramError e) noexcept {
    switch (e) {
        case DatagramError::kNone: return "ok";
        case DatagramError::kTooLong: return "datagram too long";
        case DatagramError::kBadHeader: return "bad header (want 'KDET1 seq width height count')";
        case DatagramError::kBadImageSize: return "bad image size";
        case DatagramError::kTooManyBoxes: return "too many boxes";
        case DatagramError::kBadBox: return "bad box line (want 'class score x0 y0 x1 y1')";
        case DatagramError::kTrailingData: return "data after the last box";
    }
    return "?";
}

DatagramError parseDetectionDatagram(const uint8_t* data, size_t len, DetectionFrame& out) noexcept {
    if (len >= kMaxDatagram) return DatagramError::kTooLong;
    char text[kMaxDatagram];
    std::memcpy(text, data, len);
    text[len] = '\0';
    if (std::strlen(text) != len || std::strncmp(text, "KDET1 ", 6) != 0) return DatagramError::kBadHeader;
    Cursor c{text + 6};
    double seq = 0, w = 0, h = 0, count = 0;
    if (!c.number(seq) || !c.number(w) || !c.number(h) || !c.number(count) || !c.lineEnd() ||
        !integral(seq, 0, 4294967295.0) || !integral(count, 0, 1e6)) {
        return DatagramError::kBadHeader;
    }
    if (!integral(w, 16, 8192) || !integral(h, 16, 8192)) return DatagramError::kBadImageSize;
    if (count > static_cast<double>(kMaxBoxesPerFrame)) return DatagramError::kTooManyBoxes;
    DetectionFrame f;
    f.sequence = static_cast<uint32_t>(seq);
    f.count = static_cast<size_t>(count);
    for (size_t i = 0; i < f.count; ++i) {
        double cls = 0, score = 0, x0 = 0, y0 = 0, x1 = 0, y1 = 0;
        if (!c.number(cls) || !c.number(score) || !c.number(x0) || !c.number(y0) || !c.number(x1) ||
            !c.number(y1) || !c.lineEnd() || !integral(cls, 0, 255) || score < 0.0 || score > 1.0 || x1 <= x0 ||
            y1 <= y0) {
            return DatagramError::kBadBox;
        }
        guidance::BoxDetection& b = f.boxes[i];
        b.class_id = static_cast<uint8_t>(cls);
        b.confidence = static_cast<float>(score);
        b.x_min = static_cast<float>(x0 / w);
        b.y_min = static_cast<float>(y0 / h);
        b.x_max = static_cast<float>(x1 / w);
        b.y_max = static_cast<float>(y1 / h);
    }
    while (*c.p == ' ' || *c.p == '\n' || *c.p == '\r' || *c.p == '\t') ++c.p;
    if (*c.p != '\0') return DatagramError::kTrailingData;
    out = f;
    return DatagramError::kNone;
}

size_t formatDetectionDatagram(const DetectionFrame& frame, uint32_t width_px, uint32_t height_px, char* out,
                               size_t cap) noexcept {
    int n = std::snprintf(out, cap, "KDET1 %u %u %u %u\n", static_cast<unsigned>(frame.sequence),
                          static_cast<unsigned>(width_px), static_cast<unsigned>(height_px),
                          static_cast<unsigned>(frame.count));
    if (n < 0 || static_cast<size_t>(n) >= cap) return 0;
    size_t used = static_cast<size_t>(n);
    const double w = width_px, h = height_px;
    for (size_t i = 0; i < frame.count && i < kMaxBoxesPerFrame; ++i) {
        const guidance::BoxDetection& b = frame.boxes[i];
        n = std::snprintf(out + used, cap - used, "%u %.4f %.2f %.2f %.2f %.2f\n", static_cast<unsigned>(b.class_id),
                          static_cast<double>(b.confidence), static_cast<double>(b.x_min) * w,
                          static_cast<double>(b.y_min) * h, static_cast<double>(b.x_max) * w,
                          static_cast<double>(b.y_max) * h);
        if (n < 0 || static_cast<size_t>(n) >= cap - used) return 0;
        used += static_cast<size_t>(n);
    }
    return used;
}

}  // namespace fw
