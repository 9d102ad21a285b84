// SPDX-License-Identifier: MIT
#pragma once
#include "vision/kernels/KernelTypes.hpp"

namespace vision::kernels {

// Built with -mavx2 -mfma; call only where the CPU has AVX2 (see Dispatch.cpp).
const KernelSet& avx2Kernels() noexcept;
// Built with -mavx512f -mavx512bw -mavx512vnni; call only where the CPU has them.
const KernelSet& vnniKernels() noexcept;

}  // namespace vision::kernels
