// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/detect/Detections.hpp"

namespace fw {

// The external-detector datagram (the paper's UDP link; docs/icd-detections.md), ASCII:
//   KDET1 <sequence> <image_width_px> <image_height_px> <count>\n
//   <class> <score> <x0_px> <y0_px> <x1_px> <y1_px>\n      (count lines)
// Boxes are converted to frame fractions. Anything malformed rejects the whole datagram with
// a reason, never a partial frame.
enum class DatagramError : uint8_t {
    kNone = 0, kTooLong, kBadHeader, kBadImageSize, kTooManyBoxes, kBadBox, kTrailingData
};
const char* datagramErrorName(DatagramError e) noexcept;

DatagramError parseDetectionDatagram(const uint8_t* data, size_t len, DetectionFrame& out) noexcept;
// Writes the datagram for a frame whose boxes are in frame fractions; returns bytes or 0.
size_t formatDetectionDatagram(const DetectionFrame& frame, uint32_t width_px, uint32_t height_px,
                               char* out, size_t cap) noexcept;

}  // namespace fw
