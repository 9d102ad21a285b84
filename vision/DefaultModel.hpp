// SPDX-License-Identifier: MIT
#pragma once
#include "common/Span.hpp"

namespace vision {

// The model embedded in the binary (16-byte aligned, const): the trained detector committed as
// models/kestrel-drone.kmodel, turned into a const array at build time by
// tools/model/embed_model.py. Another model may be loaded from a file at init by the
// composition root and given to loadModel() instead.
common::ConstByteSpan defaultModelBlob() noexcept;

}  // namespace vision
