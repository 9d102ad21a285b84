// SPDX-License-Identifier: MIT
// ARM builds target the Pi's Cortex-A53, which always has NEON: no run-time choice needed.
#include "vision/kernels/Reference.hpp"
#include "vision/kernels/arm/NeonKernels.hpp"

namespace vision::kernels {

size_t availableKernels(const KernelSet** sets, size_t capacity) noexcept {
    size_t n = 0;
    if (n < capacity) sets[n++] = &referenceKernels();
    if (n < capacity) sets[n++] = &neonKernels();
    return n;
}

const KernelSet& bestKernels() noexcept { return neonKernels(); }

}  // namespace vision::kernels
