// SPDX-License-Identifier: MIT
// The ONNX twin of the default model on OpenCV DNN (FP32) against the int8 engine on the same
// preprocessed test frame: the dequantised int8 heads follow the float heads within int8 error,
// and both decode to the same top detections.
#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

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

// A rendered 640x480 frame with a drone at 5 m (the committed golden frame), as RGB: the
// trained model's activations on what it was made for.
std::vector<uint8_t> testFrame() {
    const cv::Mat bgr = cv::imread("models/golden/near_5m.jpg", cv::IMREAD_COLOR);
    CHECK_TEXT(!bgr.empty() && bgr.cols == 640 && bgr.rows == 480, "cannot read models/golden/near_5m.jpg");
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    return std::vector<uint8_t>(rgb.data, rgb.data + 640 * 480 * 3);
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

// Each int8 layer rounds its output to a step and the error compounds through ~50 layers, so
// exact agreement is not expected; measured with the trained model on this frame: 93.5 % of
// box and 99.995 % of score values within 3 steps, 99.4 % / 100 % within 6, worst 13.2 / 3.3
// steps (the model before: 87.9 % / 99.997 %, 97.9 % / 100 %, 18.3 / 3.4; the worst box
// offsets sit at background anchors, whose boxes are never decoded). A wrong
// weight layout or anchor order lands most values tens of steps off.
TEST(OnnxParity, Int8HeadsFollowTheFloatHeadsWithinInt8Error) {
    const Outputs f = runDnn(dev);
    const vision::TensorInfo& bi = g_model.tensors[g_model.boxTensor];
    const vision::TensorInfo& si = g_model.tensors[g_model.scoreTensor];
    const int8_t* bq = g_engine.tensorData(g_model.boxTensor);
    const int8_t* sq = g_engine.tensorData(g_model.scoreTensor);
    double worst_box = 0.0, worst_score = 0.0;
    CHECK(shareWithin(bq, bi, f.boxes, 3.0, &worst_box) >= 0.85);
    CHECK(shareWithin(sq, si, f.scores, 3.0, &worst_score) >= 0.99);
    CHECK(shareWithin(bq, bi, f.boxes, 6.0, &worst_box) >= 0.95);
    CHECK(shareWithin(sq, si, f.scores, 6.0, &worst_score) >= 0.999);
    CHECK(worst_box <= 40.0);
    CHECK(worst_score <= 8.0);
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
    // A low floor, so weak candidates take part too, not only the drone (at 0.02 this model
    // leaves 4 boxes on this frame, too few to compare).
    CHECK(decoder.init(g_model, vision::DecoderConfig{0.01f, 0.45f}) == common::Status::kOk);
    common::FixedVector<vision::Detection, vision::kMaxDetections> a, b;
    decoder.decode(g_engine.tensorData(g_model.boxTensor), g_engine.tensorData(g_model.scoreTensor), a);
    decoder.decode(bq.data(), sq.data(), b);
    // Above the floor: the drone and many weak candidates (measured: the decoder's cap of 32 in
    // both, the drone first). Near the floor the scores come in int8 steps, and the last run of
    // tied ones (the run the cap cuts, 0.0179 here; when the cap is not reached, the one a step
    // above the floor) is where a step of int8 error decides whether a box is kept at all, so
    // which of those make it is arbitrary; the candidates above that run are compared
    // (measured: 9 of 10 matched; the model before, at a floor of 0.02, 10 of 12).
    CHECK(a.size() >= 2);
    CHECK(a[0].score >= 0.5f);  // the drone
    LONGS_EQUAL(1, matched(a, b, 1));
    size_t compared = 0;
    while (compared < a.size() && a[compared].score > a[a.size() - 1].score) ++compared;
    CHECK(compared >= 8);
    CHECK(3 * matched(a, b, compared) >= 2 * compared);
}
