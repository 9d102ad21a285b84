// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Status.hpp"

namespace hal {

enum class TensorType : uint8_t { kInt8, kFloat32 };

// A view of one tensor; the device hides its own precision (int8 CPU engine, FP16 NCS2), so
// outputs carry their type and, for int8, the affine quantisation (real = scale * (q - zero)).
struct TensorView {
    void* data = nullptr;
    size_t bytes = 0;
    TensorType type = TensorType::kInt8;
    float scale = 1.0f;
    int32_t zero_point = 0;
};

constexpr size_t kMaxOutputTensors = 4;

struct OutputSet {
    TensorView tensors[kMaxOutputTensors];
    size_t count = 0;
};

enum class PollResult : uint8_t { kReady, kPending, kIdle, kError };

// Submit-then-poll: submit() starts one inference and returns at once (kFull while one is in
// flight); poll() reports progress and, when kReady, has filled `out` with views into the
// device's own static output buffers, valid until the next submit().
class InferenceDevice {
public:
    [[nodiscard]] virtual common::Status submit(const TensorView& input) noexcept = 0;
    [[nodiscard]] virtual PollResult poll(OutputSet& out) noexcept = 0;

protected:
    ~InferenceDevice() = default;
};

}  // namespace hal
