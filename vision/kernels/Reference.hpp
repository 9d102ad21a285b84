// SPDX-License-Identifier: MIT
#pragma once
#include "vision/kernels/KernelTypes.hpp"

namespace vision::kernels {

// Plain loops, written to be obviously right; the optimised sets are tested against these.
void convReference(const ConvArgs& args, uint32_t rowBegin, uint32_t rowEnd) noexcept;
void depthwiseReference(const ConvArgs& args, uint32_t rowBegin, uint32_t rowEnd) noexcept;
void addReference(const AddArgs& args, size_t begin, size_t end) noexcept;

const KernelSet& referenceKernels() noexcept;

// The best set this machine runs (chosen at run time on x86: AVX-512 VNNI, AVX2, reference).
const KernelSet& bestKernels() noexcept;
// Every set this machine can run, reference first; returns how many were written.
size_t availableKernels(const KernelSet** sets, size_t capacity) noexcept;

}  // namespace vision::kernels
