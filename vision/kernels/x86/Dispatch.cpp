// SPDX-License-Identifier: MIT
// x86 kernel choice at run time: the optimised files are built with their own -m flags and
// must only run where the CPU has those instructions, so this file (built for the baseline)
// asks the CPU before handing them out.
#include "vision/kernels/Reference.hpp"
#include "vision/kernels/x86/X86Kernels.hpp"

namespace vision::kernels {

namespace {
bool hasAvx2() noexcept { return __builtin_cpu_supports("avx2") != 0; }
bool hasVnni() noexcept {
    return __builtin_cpu_supports("avx512f") != 0 && __builtin_cpu_supports("avx512bw") != 0 &&
           __builtin_cpu_supports("avx512vnni") != 0;
}
}  // namespace

size_t availableKernels(const KernelSet** sets, size_t capacity) noexcept {
    size_t n = 0;
    if (n < capacity) sets[n++] = &referenceKernels();
    if (hasAvx2() && n < capacity) sets[n++] = &avx2Kernels();
    if (hasAvx2() && hasVnni() && n < capacity) sets[n++] = &vnniKernels();
    return n;
}

const KernelSet& bestKernels() noexcept {
    if (hasAvx2() && hasVnni()) return vnniKernels();
    if (hasAvx2()) return avx2Kernels();
    return referenceKernels();
}

}  // namespace vision::kernels
