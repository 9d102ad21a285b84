// SPDX-License-Identifier: MIT
#pragma once
#include "common/Span.hpp"
#include "common/Status.hpp"
#include "vision/ErrorText.hpp"
#include "vision/Model.hpp"

namespace vision {

// Parses and validates a model blob (vision/ModelFormat.hpp) into `model`. Everything the
// kernels rely on is checked here, once, so inference runs without re-checking: size and CRC,
// magic and version, table bounds, every shape chaining through every layer, data ranges,
// quantisation ranges that keep accumulators inside int32. Any failure returns kInvalid or
// kUnsupported (unknown version) with `error` saying what and where; it never reads outside
// the blob. The blob must outlive `model` (weights are used in place) and be 4-byte aligned.
[[nodiscard]] common::Status loadModel(common::ConstByteSpan blob, Model& model,
                                       ErrorText& error) noexcept;

namespace detail {
// Byte offsets of a layer's arrays as the blob states them, before they are checked.
struct LayerOffsets {
    uint32_t weights = 0;
    uint32_t bias = 0;
    uint32_t quant = 0;
};
// Checks layer `index` of a partly loaded model against the shapes, the blob body (header
// included, CRC excluded) and the tensors produced so far; on success points the layer's arrays
// into the blob and marks its output produced.
[[nodiscard]] bool validateLayer(Model& model, size_t index, const LayerOffsets& offsets,
                                 common::ConstByteSpan body, bool* produced,
                                 ErrorText& error) noexcept;
}  // namespace detail

}  // namespace vision
