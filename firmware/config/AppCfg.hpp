// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

namespace fw::cfg {

// Largest camera frame the App accepts: 640x480 YUYV (the Pi Camera V2 default mode here).
constexpr uint32_t kMaxFrameWidthPx = 640;
constexpr uint32_t kMaxFrameHeightPx = 480;
constexpr size_t kFrameBufferBytes = size_t{kMaxFrameWidthPx} * kMaxFrameHeightPx * 2;

// Detection job slice and its unit (rows per tile of the frame scan).
constexpr uint32_t kDetectSliceUs = 3000;
constexpr uint32_t kDetectTileRows = 16;

}  // namespace fw::cfg
