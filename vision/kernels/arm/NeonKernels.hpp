// SPDX-License-Identifier: MIT
#pragma once
#include "vision/kernels/KernelTypes.hpp"

namespace vision::kernels {

// NEON kernels for the Cortex-A53 (armhf with -mfpu=neon-fp-armv8, and aarch64).
const KernelSet& neonKernels() noexcept;

}  // namespace vision::kernels
