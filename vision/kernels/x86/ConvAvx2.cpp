// SPDX-License-Identifier: MIT
#include "vision/kernels/Reference.hpp"
#include "vision/kernels/x86/X86Kernels.hpp"

namespace vision::kernels {
const KernelSet& avx2Kernels() noexcept {
    static constexpr KernelSet kSet{"avx2", convReference, depthwiseReference, addReference};
    return kSet;
}
}  // namespace vision::kernels
