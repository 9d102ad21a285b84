// SPDX-License-Identifier: MIT
// The ONNX twin of the default model on OpenCV DNN (FP32) against the int8 engine on the same
// preprocessed test frame: the dequantised int8 heads follow the float heads within int8 error,
// and both decode to the same top detections.
#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include "CppUTest/TestHarness.h"
#include "hal/opencv/OpenCvDnnDevice.hpp"
#include "vision/DefaultModel.hpp"
#include "vision/Engine.hpp"
#include "vision/ModelLoader.hpp"
#include "vision/Preprocess.hpp"
#include "vision/SsdDecoder.hpp"
#include "vision/kernels/Reference.hpp"

namespace {
constexpr size_t kArenaBytes = 4u << 20;
alignas(16) uint8_t g_arena[kArenaBytes];
vision::Model g_model;
vision::Engine g_engine;

// A 640x480 RGB scene: sky gradient, a dark blob and a bright bar, so activations vary.
std::vector<uint8_t> testFrame() {
    std::vector<uint8_t> rgb(640 * 480 * 3);
    for (uint32_t y = 0; y < 480; ++y)
        for (uint32_t x = 0; x < 640; ++x) {
            uint8_t* p = &rgb[(y * 640 + x) * 3];
            p[0] = static_cast<uint8_t>(90 + y / 4);
            p[1] = static_cast<uint8_t>(120 + y / 5);
            p[2] = static_cast<uint8_t>(200 - x / 8);
            if ((x - 300) * (x - 300) + (y - 200) * (y - 200) < 900) p[0] = p[1] = p[2] = 30;
            if (x > 450 && x < 600 && y > 350 && y < 370) p[0] = p[1] = p[2] = 250;
        }
    return rgb;
}

struct Outputs {
    std::vector<float> boxes, scores;
};

Outputs runDnn(hal::opencv::OpenCvDnnDevice& dev) {
    const vision::TensorInfo& in = g_engine.inputInfo();
    const hal::TensorView view{g_engine.input().data(), g_engine.input().size(),
                               hal::TensorType::kInt8, in.scale, in.zeroPoint};
    CHECK(dev.submit(view) == common::Status::kOk);
    hal::OutputSet out;
    hal::PollResult r;
    while ((r = dev.poll(out)) == hal::PollResult::kPending) std::this_thread::yield();
    CHECK(r == hal::PollResult::kReady);
    LONGS_EQUAL(2, out.count);
    const float* b = static_cast<const float*>(out.tensors[0].data);
    const float* s = static_cast<const float*>(out.tensors[1].data);
    return Outputs{std::vector<float>(b, b + out.tensors[0].bytes / 4),
                   std::vector<float>(s, s + out.tensors[1].bytes / 4)};
}

// Share of elements whose int8 value lies within `steps` quantisation steps of the float value.
double shareWithin(const int8_t* q, const vision::TensorInfo& info, const std::vector<float>& f,
                   double steps, double* worst_steps) {
    size_t ok = 0;
    *worst_steps = 0.0;
    for (size_t i = 0; i < f.size(); ++i) {
        const double d = std::fabs(info.scale * (q[i] - info.zeroPoint) - f[i]) / info.scale;
        *worst_steps = std::max(*worst_steps, d);
        if (d <= steps) ++ok;
    }
    return static_cast<double>(ok) / static_cast<double>(f.size());
}
// How many of a's first n detections have one of the same class in b overlapping it by IoU 0.5.
size_t matched(const common::IFixedVector<vision::Detection>& a,
               const common::IFixedVector<vision::Detection>& b, size_t n) {
    size_t count = 0;
    for (size_t i = 0; i < n && i < a.size(); ++i)
        for (size_t j = 0; j < b.size(); ++j)
            if (a[i].classId == b[j].classId && vision::iou(a[i].box, b[j].box) >= 0.5f) {
                ++count;
                break;
            }
    return count;
}
}  // namespace

TEST_GROUP(OnnxParity) {
    hal::opencv::OpenCvDnnDevice dev;
    void setup() override {
        vision::ErrorText e;
        CHECK(vision::loadModel(vision::defaultModelBlob(), g_model, e) == common::Status::kOk);
        CHECK(g_engine.init(g_model, common::ByteSpan(g_arena, kArenaBytes),
                            vision::kernels::bestKernels(), e) == common::Status::kOk);
        vision::Preprocess pre;
        CHECK(pre.init(g_engine.inputInfo(), g_model.inputMean, g_model.inputStd) == common::Status::kOk);
        const std::vector<uint8_t> rgb = testFrame();
        const vision::ImageView view{rgb.data(), 640, 480, 640 * 3, vision::PixelLayout::kRgb24};
        CHECK(pre.run(view, vision::Roi{}, g_engine.input()) == common::Status::kOk);
        g_engine.runToEnd();
        const common::Status s = dev.open(KESTREL_DEFAULT_ONNX, hal::opencv::DnnConfig{});
        STRCMP_EQUAL("", dev.lastError());
        CHECK(s == common::Status::kOk);
    }
};

TEST(OnnxParity, FloatHeadsHaveTheBlobsShapeAndAnchorCount) {
    LONGS_EQUAL(g_model.numAnchors, dev.anchors());
    LONGS_EQUAL(g_model.numClasses, dev.classes());
}

// Each int8 layer rounds its output to a step and the error compounds through ~60 layers, so
// exact agreement is not expected; measured on this frame: 95% of box and 99% of score values
// within 3 steps, 99.6% / 100% within 6, worst 9.5 / 5.7 steps, against a box spread of 29
// steps RMS (a wrong weight layout or anchor order lands most values tens of steps off).
TEST(OnnxParity, Int8HeadsFollowTheFloatHeadsWithinInt8Error) {
    const Outputs f = runDnn(dev);
    const vision::TensorInfo& bi = g_model.tensors[g_model.boxTensor];
    const vision::TensorInfo& si = g_model.tensors[g_model.scoreTensor];
    const int8_t* bq = g_engine.tensorData(g_model.boxTensor);
    const int8_t* sq = g_engine.tensorData(g_model.scoreTensor);
    double worst_box = 0.0, worst_score = 0.0;
    CHECK(shareWithin(bq, bi, f.boxes, 3.0, &worst_box) >= 0.90);
    CHECK(shareWithin(sq, si, f.scores, 3.0, &worst_score) >= 0.95);
    CHECK(shareWithin(bq, bi, f.boxes, 6.0, &worst_box) >= 0.99);
    CHECK(shareWithin(sq, si, f.scores, 6.0, &worst_score) >= 0.99);
    CHECK(worst_box <= 16.0);
    CHECK(worst_score <= 16.0);
}

// The float heads quantised onto the blob's head quantisation go through the firmware's decoder.
TEST(OnnxParity, BothDecodeToTheSameTopDetections) {
    const Outputs f = runDnn(dev);
    const vision::TensorInfo& bi = g_model.tensors[g_model.boxTensor];
    const vision::TensorInfo& si = g_model.tensors[g_model.scoreTensor];
    std::vector<int8_t> bq(f.boxes.size()), sq(f.scores.size());
    hal::opencv::quantise(f.boxes.data(), f.boxes.size(), bi.scale, bi.zeroPoint, bq.data());
    hal::opencv::quantise(f.scores.data(), f.scores.size(), si.scale, si.zeroPoint, sq.data());
    vision::SsdDecoder decoder;
    CHECK(decoder.init(g_model, vision::DecoderConfig{0.5f, 0.45f}) == common::Status::kOk);
    common::FixedVector<vision::Detection, vision::kMaxDetections> a, b;
    decoder.decode(g_engine.tensorData(g_model.boxTensor), g_engine.tensorData(g_model.scoreTensor), a);
    decoder.decode(bq.data(), sq.data(), b);
    LONGS_EQUAL(a.size(), b.size());
    CHECK(a.size() >= 10);
    // The random weights saturate many scores near 0.98, so near-ties may swap places; what
    // must hold is that the same boxes come out (measured: top 10 all, 31 of 32 overall).
    LONGS_EQUAL(10, matched(a, b, 10));
    CHECK(matched(a, b, a.size()) + 3 >= a.size());
}
