// SPDX-License-Identifier: MIT
#include "vision/kernels/Reference.hpp"
#include "vision/kernels/x86/X86Kernels.hpp"

namespace vision::kernels {
const KernelSet& vnniKernels() noexcept {
    static constexpr KernelSet kSet{"avx512-vnni", convReference, depthwiseReference, addReference};
    return kSet;
}
}  // namespace vision::kernels
