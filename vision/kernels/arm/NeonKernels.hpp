// SPDX-License-Identifier: MIT
#pragma once
#include "vision/kernels/KernelTypes.hpp"

namespace vision::kernels {

// NEON kernels for the Cortex-A53 (armhf with -mfpu=neon-fp-armv8, and aarch64).
const KernelSet& neonKernels() noexcept;
void convNeon(const ConvArgs& args, uint32_t rowBegin, uint32_t rowEnd) noexcept;
void convNeonLong(const ConvArgs& args, uint32_t rowBegin, uint32_t rowEnd) noexcept;
size_t convPackedBytesNeon(const ConvArgs& args) noexcept;
void convPackNeon(const ConvArgs& args, uint8_t* destination) noexcept;
void depthwiseNeon(const ConvArgs& args, uint32_t rowBegin, uint32_t rowEnd) noexcept;
void addNeon(const AddArgs& args, size_t begin, size_t end) noexcept;

}  // namespace vision::kernels
