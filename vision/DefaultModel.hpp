// SPDX-License-Identifier: MIT
#pragma once
#include "common/Span.hpp"

namespace vision {

// The model embedded in the binary (16-byte aligned, const): generated at build time by
// tools/model/make_random_model.py until the trained model replaces it. Another model may be
// loaded from a file at init by the composition root and given to loadModel() instead.
common::ConstByteSpan defaultModelBlob() noexcept;

}  // namespace vision
