// SPDX-License-Identifier: MIT
// libFuzzer target for the model loader. Each input is tried twice: as it is (so truncation,
// bad magic, bad CRC are exercised), and with its size field and CRC re-stamped (so mutations
// reach the table, layer and shape checks behind the CRC). A blob that loads and is small
// enough is then run with the reference and the best kernels, which must agree bit for bit:
// whatever passes validation must be safe to execute.
#include <cstdint>
#include <cstring>
#include <initializer_list>

#include "vision/Crc32.hpp"
#include "vision/Engine.hpp"
#include "vision/ModelLoader.hpp"
#include "vision/kernels/Reference.hpp"

namespace {

constexpr size_t kMaxBlob = 1 << 20;
constexpr size_t kArenaBytes = 256 * 1024;
constexpr uint64_t kMaxRunMacs = 2000000;
alignas(16) uint8_t g_blob[kMaxBlob];
alignas(16) uint8_t g_arenaRef[kArenaBytes];
alignas(16) uint8_t g_arenaOpt[kArenaBytes];
vision::Model g_model;
vision::Engine g_ref;
vision::Engine g_opt;

void put32(uint8_t* p, uint32_t v) {
    for (int k = 0; k < 4; ++k) p[k] = static_cast<uint8_t>(v >> (8 * k));
}

void runBoth() {
    vision::ErrorText e;
    if (g_model.macs > kMaxRunMacs) return;
    const common::ByteSpan a(g_arenaRef, kArenaBytes), b(g_arenaOpt, kArenaBytes);
    if (g_ref.init(g_model, a, vision::kernels::referenceKernels(), e) != common::Status::kOk) return;
    if (g_opt.init(g_model, b, vision::kernels::bestKernels(), e, 1000) != common::Status::kOk)
        __builtin_trap();  // same plan, same arena size: cannot differ
    for (size_t i = 0; i < g_ref.input().size(); ++i)
        g_ref.input()[i] = g_opt.input()[i] = static_cast<int8_t>(i * 37u);
    g_ref.runToEnd();
    g_opt.runToEnd();
    for (uint16_t t : {g_model.boxTensor, g_model.scoreTensor}) {
        const size_t n = g_model.tensors[t].shape.elements();
        if (std::memcmp(g_ref.tensorData(t), g_opt.tensorData(t), n) != 0) __builtin_trap();
    }
}

void tryLoad(size_t size) {
    vision::ErrorText e;
    const common::Status s = vision::loadModel(common::ConstByteSpan(g_blob, size), g_model, e);
    if (s != common::Status::kOk && e.empty()) __builtin_trap();  // every refusal says why
    if (s == common::Status::kOk) runBoth();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > kMaxBlob) return 0;
    std::memcpy(g_blob, data, size);
    tryLoad(size);
    if (size >= 100) {
        put32(g_blob + 8, static_cast<uint32_t>(size));
        put32(g_blob + size - 4, vision::crc32(g_blob, size - 4));
        tryLoad(size);
    }
    return 0;
}
