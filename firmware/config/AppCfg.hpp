// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

namespace fw::cfg {

// Largest camera frame the App accepts: 640x480 YUYV (the Pi Camera V2 default mode here).
constexpr uint32_t kMaxFrameWidthPx = 640;
constexpr uint32_t kMaxFrameHeightPx = 480;
constexpr size_t kFrameBufferBytes = size_t{kMaxFrameWidthPx} * kMaxFrameHeightPx * 2;

// Detection: the int8 engine's slice per minor frame, and its activation arena (the default
// model needs 1.5 MB of activations plus up to 1.5 MB of weights repacked for the optimised
// kernels; a model that does not fit is refused at init with the bytes it needs).
constexpr uint32_t kDetectSliceUs = 2000;
// A detect run may also finish an inference (decode + NMS) or preprocess a new frame after its
// slice: the row's budget allows for that one extra unit.
constexpr uint32_t kDetectUnitAllowanceUs = 1500;
constexpr size_t kInferenceArenaBytes = size_t{4} << 20;

}  // namespace fw::cfg
