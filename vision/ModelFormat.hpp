// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

// The kestrel int8 model blob, version 1. All fields little-endian; every table offset counts
// from the blob's first byte and is 4-aligned; the last 4 bytes are the CRC-32 (IEEE) of all
// bytes before them. tools/model/kmodel.py writes this layout; keep the two in step.
//
// Header (kHeaderBytes):
//   0 u32 magic 'KSTM'      4 u16 version         6 u16 header bytes   8 u32 total bytes
//  12 u16 tensors          14 u16 layers         16 u16 input tensor  18 u16 box tensor
//  20 u16 score tensor     22 u16 classes        24 u32 anchors       28 u32 tensor table
//  32 u32 layer table      36 u32 anchor table   40 u32 class table   44 f32 variance[4]
//  60 f32 input mean       64 f32 input std      68 u32 MACs per frame
//  72 u16 input h, w, c (a copy of the input tensor's shape)  78.. reserved, zero
// Tensor record (kTensorRecordBytes): u16 h, w, c, 0; f32 scale; i32 zero point.
// Layer record (kLayerRecordBytes): u8 op, kernel, stride, inputs, axis; i8 act min, act max;
//   u8 0; u16 input[8]; u16 output, 0; u32 weights offset, weights count (int8),
//   bias offset, bias count (int32), quant offset, quant count (int32).
// Anchor record: f32 cy, cx, h, w (normalised to the model input).
// Class record (kClassRecordBytes): char name[16] (NUL-padded); f32 width_m, height_m.
namespace vision::format {

constexpr uint32_t kMagic = 0x4D54534Bu;  // "KSTM" read as little-endian u32
constexpr uint16_t kVersion = 1;
constexpr size_t kHeaderBytes = 96;
constexpr size_t kTensorRecordBytes = 16;
constexpr size_t kLayerRecordBytes = 52;
constexpr size_t kAnchorRecordBytes = 16;
constexpr size_t kClassRecordBytes = 24;
constexpr size_t kCrcBytes = 4;

}  // namespace vision::format
