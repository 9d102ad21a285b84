// SPDX-License-Identifier: MIT
#pragma once
#include "common/Span.hpp"
#include "common/Status.hpp"
#include "hal/sim/Image.hpp"

namespace hal::sim {

// Reads a binary PGM (P5, grey) or PPM (P6, RGB) with maxval <= 255 into caller storage, at init,
// so an image sequence can come from files without OpenCV. out views the storage.
// kNotOpen: no such file; kInvalid: not a P5/P6 file we can read, or truncated;
// kFull: storage smaller than the image.
[[nodiscard]] common::Status readPnm(const char* path, common::ByteSpan storage, Image& out) noexcept;

}  // namespace hal::sim
