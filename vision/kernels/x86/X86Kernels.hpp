// SPDX-License-Identifier: MIT
#pragma once
#include "vision/kernels/KernelTypes.hpp"

namespace vision::kernels {

// Built with -mavx2 -mfma; call only where the CPU has AVX2 (see Dispatch.cpp).
const KernelSet& avx2Kernels() noexcept;
void convAvx2(const ConvArgs& args, uint32_t rowBegin, uint32_t rowEnd) noexcept;
size_t convPackedBytesAvx2(const ConvArgs& args) noexcept;
void convPackAvx2(const ConvArgs& args, uint8_t* destination) noexcept;
void convAvx2Long(const ConvArgs& args, uint32_t rowBegin, uint32_t rowEnd) noexcept;
void depthwiseAvx2(const ConvArgs& args, uint32_t rowBegin, uint32_t rowEnd) noexcept;
void addAvx2(const AddArgs& args, size_t begin, size_t end) noexcept;

// Built with -mavx512f -mavx512bw -mavx512vnni; call only where the CPU has them. Its add is
// the AVX2 one (memory-bound); its depthwise is AVX-512 (DepthwiseAvx512.cpp, no VNNI needed).
const KernelSet& vnniKernels() noexcept;
void convVnni(const ConvArgs& args, uint32_t rowBegin, uint32_t rowEnd) noexcept;
size_t convPackedBytesVnni(const ConvArgs& args) noexcept;
void convPackVnni(const ConvArgs& args, uint8_t* destination) noexcept;
void depthwiseAvx512(const ConvArgs& args, uint32_t rowBegin, uint32_t rowEnd) noexcept;

}  // namespace vision::kernels
