// SPDX-License-Identifier: MIT
// kestrel-bench: latency of the int8 engine on the default model (or --model FILE), per kernel
// set this machine runs. Median and p90 over --runs timed inferences after --warmup untimed
// ones; MACs per frame and the GMAC/s they imply. On the host, also OpenCV DNN FP32 on the
// model's ONNX twin with the same input, alternated run by run with the int8 set the firmware
// picks (or --set's), and a last line for scripts:
//   bench: int8_ms=<median> opencv_ms=<median> ratio=<opencv_ms / int8_ms>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "vision/DefaultModel.hpp"
#include "vision/Engine.hpp"
#include "vision/ModelLoader.hpp"
#include "vision/Preprocess.hpp"
#include "vision/SsdDecoder.hpp"
#include "vision/kernels/Reference.hpp"
#ifdef KESTREL_BENCH_OPENCV
#include "vision/bench/OpenCvBench.hpp"
#endif

namespace {

constexpr size_t kArenaBytes = 4u << 20;
alignas(16) uint8_t g_arena[kArenaBytes];
vision::Model g_model;
vision::Engine g_engine;

double runOnceMs() {
    const auto t0 = std::chrono::steady_clock::now();
    g_engine.runToEnd();
    const auto t1 = std::chrono::steady_clock::now();
    return std::chrono::duration<double, std::milli>(t1 - t0).count();
}

void fillInput() {
    uint32_t seed = 1;
    for (int8_t& q : g_engine.input()) {
        seed = seed * 1664525u + 1013904223u;
        q = static_cast<int8_t>(static_cast<int32_t>(seed >> 24) - 128);
    }
}

int benchSet(const vision::kernels::KernelSet& set, int runs, int warmup) {
    vision::ErrorText error;
    if (g_engine.init(g_model, common::ByteSpan(g_arena, kArenaBytes), set, error) !=
        common::Status::kOk) {
        std::fprintf(stderr, "kestrel-bench: %s\n", error.text());
        return 1;
    }
    fillInput();
    for (int i = 0; i < warmup; ++i) runOnceMs();
    std::vector<double> ms;
    for (int i = 0; i < runs; ++i) ms.push_back(runOnceMs());
    std::sort(ms.begin(), ms.end());
    const double median = ms[ms.size() / 2];
    const double p90 = ms[std::min(ms.size() - 1, ms.size() * 9 / 10)];
    const double gmacs = static_cast<double>(g_model.macs) / (median * 1e6);
    std::printf("%-12s median %8.2f ms   p90 %8.2f ms   %6.2f GMAC/s   (%d runs; arena %llu B "
                "incl. %u B packed weights)\n",
                set.name, median, p90, gmacs, runs,
                static_cast<unsigned long long>(g_engine.arenaBytesNeeded()),
                g_engine.packedWeightBytes());
    return 0;
}

// The whole per-frame path with the best kernels: a 640x480 YUYV frame through preprocessing,
// inference and SSD decoding.
int benchPipeline(int runs, int warmup) {
    static uint8_t frame[640 * 480 * 2];
    for (size_t i = 0; i < sizeof frame; ++i) frame[i] = static_cast<uint8_t>((i * 7) ^ (i >> 9));
    vision::ErrorText error;
    if (g_engine.init(g_model, common::ByteSpan(g_arena, kArenaBytes),
                      vision::kernels::bestKernels(), error) != common::Status::kOk)
        return 1;
    static vision::Preprocess pre;
    static vision::SsdDecoder decoder;
    static common::FixedVector<vision::Detection, vision::kMaxDetections> dets;
    if (pre.init(g_engine.inputInfo(), g_model.inputMean, g_model.inputStd) != common::Status::kOk ||
        decoder.init(g_model, vision::DecoderConfig{0.3f, 0.45f}) != common::Status::kOk)
        return 1;
    const vision::ImageView view{frame, 640, 480, 1280, vision::PixelLayout::kYuyv};
    std::vector<double> total, prep, post;
    for (int i = 0; i < warmup + runs; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        if (pre.run(view, vision::Roi{}, g_engine.input()) != common::Status::kOk) return 1;
        const auto t1 = std::chrono::steady_clock::now();
        g_engine.runToEnd();
        const auto t2 = std::chrono::steady_clock::now();
        decoder.decode(g_engine.tensorData(g_model.boxTensor),
                       g_engine.tensorData(g_model.scoreTensor), dets);
        const auto t3 = std::chrono::steady_clock::now();
        if (i < warmup) continue;
        total.push_back(std::chrono::duration<double, std::milli>(t3 - t0).count());
        prep.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
        post.push_back(std::chrono::duration<double, std::milli>(t3 - t2).count());
    }
    for (auto* v : {&total, &prep, &post}) std::sort(v->begin(), v->end());
    const size_t m = total.size() / 2, p = std::min(total.size() - 1, total.size() * 9 / 10);
    std::printf("pipeline (%s): median %.2f ms  p90 %.2f ms  [preprocess median %.2f ms, "
                "decode+NMS median %.2f ms, %zu detections]\n",
                vision::kernels::bestKernels().name, total[m], total[p], prep[m], post[m],
                dets.size());
    return 0;
}

uint64_t steadyUs(void*) {
    return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                     std::chrono::steady_clock::now().time_since_epoch())
                                     .count());
}

// Time per layer kind: with one tile per layer, step(0) runs exactly one layer.
void profileLayers(const vision::kernels::KernelSet& set, int runs, bool perLayer) {
    vision::ErrorText error;
    if (g_engine.init(g_model, common::ByteSpan(g_arena, kArenaBytes), set, error, 1u << 31) !=
        common::Status::kOk)
        return;
    // Indexed by OpType but for conv, which splits by kernel into 0 and 1.
    const char* names[] = {"conv1x1", "conv3x3", "depthwise", "add", "concat", "reshape", "upsample"};
    constexpr int kKinds = sizeof names / sizeof names[0];
    double total[kKinds] = {};
    std::vector<double> layerMs(g_model.numLayers, 0.0);
    const vision::TimeSource none{steadyUs, nullptr};
    for (int r = 0; r < runs; ++r) {
        g_engine.begin();
        for (size_t i = 0; i < g_model.numLayers; ++i) {
            const vision::LayerInfo& l = g_model.layers[i];
            const auto t0 = std::chrono::steady_clock::now();
            (void)g_engine.step(0, none);
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            const int kind = l.op == vision::OpType::kConv2d ? (l.kernel == 1 ? 0 : 1)
                                                             : static_cast<int>(l.op) + 0;
            if (kind < kKinds) total[kind] += ms / runs;
            layerMs[i] += ms / runs;
        }
    }
    std::printf("%s per layer kind (mean of %d runs):", set.name, runs);
    for (int k = 0; k < kKinds; ++k) std::printf("  %s %.2f ms", names[k], total[k]);
    std::printf("\n");
    if (!perLayer) return;
    const char* ops[] = {"conv", "dw", "add", "concat", "reshape", "upsample"};
    std::printf("  layer  op       k s  input          output          MMAC    ms     GMAC/s\n");
    for (size_t i = 0; i < g_model.numLayers; ++i) {
        const vision::LayerInfo& l = g_model.layers[i];
        const vision::Shape in = g_model.tensors[l.inputs[0]].shape;
        const vision::Shape out = g_model.tensors[l.output].shape;
        const double mmac = static_cast<double>(vision::layerMacs(g_model, l)) / 1e6;
        const unsigned op = static_cast<unsigned>(l.op) - 1u;  // OpType counts from 1
        std::printf("  %5zu  %-7s  %u %u  %3ux%3ux%4u  %3ux%3ux%4u  %6.2f  %6.3f  %6.2f\n", i,
                    op < sizeof ops / sizeof ops[0] ? ops[op] : "?", l.kernel, l.stride, in.h, in.w, in.c, out.h, out.w, out.c,
                    mmac, layerMs[i], layerMs[i] > 0 ? mmac / layerMs[i] : 0.0);
    }
}

// A model blob from a file, 4-byte aligned as the loader wants; empty if unreadable.
std::vector<uint32_t> readBlob(const char* path, size_t& bytes) {
    std::ifstream f(path, std::ios::binary);
    const std::string data((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    bytes = f ? data.size() : 0;
    std::vector<uint32_t> words((bytes + 3) / 4);
    if (bytes > 0) std::memcpy(words.data(), data.data(), bytes);
    return words;
}

#ifdef KESTREL_BENCH_OPENCV
// The int8 engine with `set` and OpenCV DNN FP32, alternated run by run on the same input
// (fillInput, dequantised for OpenCV); prints both and the line scripts read.
int benchOpenCv(const vision::kernels::KernelSet& set, const std::string& onnx, int threads, int runs,
                int warmup) {
    vision::ErrorText error;
    if (g_engine.init(g_model, common::ByteSpan(g_arena, kArenaBytes), set, error) != common::Status::kOk) return 1;
    fillInput();
    vision::bench::OpenCvDnnRunner cv;
    if (!cv.open(onnx.c_str(), g_engine.input().data(), g_engine.inputInfo(), threads)) return 1;
    std::vector<double> int8_ms, cv_ms;
    for (int i = 0; i < warmup + runs; ++i) {
        const double a = runOnceMs(), b = cv.runOnceMs();
        if (b < 0.0) return 1;
        if (i < warmup) continue;
        int8_ms.push_back(a);
        cv_ms.push_back(b);
    }
    std::sort(int8_ms.begin(), int8_ms.end());
    std::sort(cv_ms.begin(), cv_ms.end());
    const size_t m = cv_ms.size() / 2, p = std::min(cv_ms.size() - 1, cv_ms.size() * 9 / 10);
    const double macs = static_cast<double>(g_model.macs);
    std::printf("interleaved, %d runs each after %d warm-up, OpenCV on %d thread%s (%s):\n", runs, warmup,
                threads, threads == 1 ? "" : "s", onnx.c_str());
    std::printf("  int8 %-12s median %8.2f ms   p90 %8.2f ms   %6.2f GMAC/s\n", set.name, int8_ms[m],
                int8_ms[p], macs / (int8_ms[m] * 1e6));
    std::printf("  opencv-fp32       median %8.2f ms   p90 %8.2f ms   %6.2f GMAC/s   (%.1f MMAC)\n",
                cv_ms[m], cv_ms[p], macs / (cv_ms[m] * 1e6), macs / 1e6);
    std::printf("bench: int8_ms=%.3f opencv_ms=%.3f ratio=%.3f\n", int8_ms[m], cv_ms[m], cv_ms[m] / int8_ms[m]);
    return 0;
}
#endif

const char* kUsage =
    "usage: kestrel-bench [--model FILE.kmodel] [--onnx FILE.onnx] [--threads N] [--runs N]\n"
    "                     [--warmup N] [--set NAME] [--layers | --per-layer]\n"
    "  --model   blob to time (default: the embedded model); its ONNX twin defaults to the same\n"
    "            name with .onnx (for the embedded model, the build's generated one)\n"
    "  --threads threads OpenCV DNN may use (default 1; the int8 engine always runs on one)\n";

}  // namespace

int main(int argc, char** argv) {
    int runs = 200, warmup = 10, threads = 1;
    bool layers = false, perLayer = false;
    const char* only = nullptr;
    const char* model_path = nullptr;
    std::string onnx;
#ifdef KESTREL_DEFAULT_ONNX
    onnx = KESTREL_DEFAULT_ONNX;
#endif
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
        else if (!std::strcmp(argv[i], "--warmup") && i + 1 < argc) warmup = std::atoi(argv[++i]);
        else if (!std::strcmp(argv[i], "--set") && i + 1 < argc) only = argv[++i];
        else if (!std::strcmp(argv[i], "--layers")) layers = true;
        else if (!std::strcmp(argv[i], "--per-layer")) layers = perLayer = true;
        else if (!std::strcmp(argv[i], "--model") && i + 1 < argc) model_path = argv[++i];
        else if (!std::strcmp(argv[i], "--onnx") && i + 1 < argc) onnx = argv[++i];
        else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = std::max(1, std::atoi(argv[++i]));
        else {
            std::fputs(kUsage, stderr);
            return 2;
        }
    }
    vision::ErrorText error;
    size_t blob_bytes = vision::defaultModelBlob().size();
    std::vector<uint32_t> file_blob;
    common::ConstByteSpan blob = vision::defaultModelBlob();
    if (model_path != nullptr) {
        file_blob = readBlob(model_path, blob_bytes);
        if (blob_bytes == 0) {
            std::fprintf(stderr, "kestrel-bench: cannot read %s\n", model_path);
            return 1;
        }
        blob = common::ConstByteSpan(reinterpret_cast<const uint8_t*>(file_blob.data()), blob_bytes);
        const std::string m = model_path;
        const size_t dot = m.rfind('.');
        bool onnx_given = false;
        for (int i = 1; i < argc; ++i) onnx_given |= !std::strcmp(argv[i], "--onnx");
        if (!onnx_given) onnx = (dot == std::string::npos ? m : m.substr(0, dot)) + ".onnx";
    }
    if (vision::loadModel(blob, g_model, error) != common::Status::kOk) {
        std::fprintf(stderr, "kestrel-bench: %s: %s\n", model_path ? model_path : "default model", error.text());
        return 1;
    }
    if (g_engine.init(g_model, common::ByteSpan(g_arena, kArenaBytes),
                      vision::kernels::referenceKernels(), error) != common::Status::kOk) {
        std::fprintf(stderr, "kestrel-bench: %s\n", error.text());
        return 1;
    }
    std::printf("model: %s, %u layers, %u anchors, %.1f MMAC/frame\n",
                model_path ? model_path : "default (models/kestrel-drone.kmodel)", g_model.numLayers,
                g_model.numAnchors, static_cast<double>(g_model.macs) / 1e6);
    std::printf("memory: activations %llu B + weights blob %zu B; best set here: %s\n",
                static_cast<unsigned long long>(g_engine.arenaBytesNeeded()), blob_bytes,
                vision::kernels::bestKernels().name);
    std::printf("timing: one thread, whole inference (runToEnd), std::chrono::steady_clock\n");
    const vision::kernels::KernelSet* sets[4];
    const size_t n = vision::kernels::availableKernels(sets, 4);
    int rc = 0;
    const vision::kernels::KernelSet* compared = &vision::kernels::bestKernels();  // or --set's
    for (size_t i = 0; i < n; ++i)
        if (only == nullptr || !std::strcmp(only, sets[i]->name)) {
            rc |= benchSet(*sets[i], runs, warmup);
            if (only != nullptr) compared = sets[i];
            if (layers) profileLayers(*sets[i], 5, perLayer);
        }
    if (only == nullptr) rc |= benchPipeline(runs, warmup);
#ifdef KESTREL_BENCH_OPENCV
    rc |= benchOpenCv(*compared, onnx, threads, runs, warmup);
#else
    (void)threads;
    (void)compared;
    std::printf("OpenCV DNN comparison: not measured (no OpenCV in this build)\n");
#endif
    return rc;
}
