// SPDX-License-Identifier: MIT
#include "vision/kernels/Reference.hpp"
#include "vision/kernels/arm/NeonKernels.hpp"

namespace vision::kernels {
const KernelSet& neonKernels() noexcept {
    static constexpr KernelSet kSet{"neon", convReference, depthwiseReference, addReference};
    return kSet;
}
}  // namespace vision::kernels
