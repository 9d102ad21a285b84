// SPDX-License-Identifier: MIT
#include "tools/kestrel-detect/Detector.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <thread>

#include "common/FixedVector.hpp"
#include "guidance/CameraModel.hpp"
#include "guidance/TargetPositioning.hpp"
#include "hal/opencv/OpenCvDnnDevice.hpp"
#include "vision/DefaultModel.hpp"
#include "vision/Engine.hpp"
#include "vision/ModelLoader.hpp"
#include "vision/SsdDecoder.hpp"
#include "vision/kernels/Reference.hpp"

namespace kdetect {

namespace {
constexpr size_t kArenaBytes = 8u << 20;
constexpr uint8_t kDroneClass = 1;  // guidance's class table: the medium airframe, as the firmware
}  // namespace

struct Detector::Impl {
    std::vector<uint32_t> blob;
    std::vector<uint64_t> arena = std::vector<uint64_t>(kArenaBytes / 8 + 2);
    vision::Model model;
    vision::Engine engine;
    vision::Preprocess pre;
    vision::SsdDecoder decoder;
    hal::opencv::OpenCvDnnDevice dnn;
    EngineKind kind = EngineKind::kInt8;
    float threshold = 0.5f;
    std::vector<int8_t> boxes_q, scores_q;

    bool runDnn(std::string& error);
    void place(const vision::Detection& d, uint32_t w, uint32_t h, std::vector<Box>& out) const;
};

Detector::Detector() : m_impl(std::make_unique<Impl>()) {}
Detector::~Detector() = default;

bool Detector::init(const std::string& blob_path, const std::string& onnx, EngineKind engine,
                    float threshold, std::string& error) {
    Impl& d = *m_impl;
    d.kind = engine;
    d.threshold = threshold;
    common::ConstByteSpan bytes = vision::defaultModelBlob();
    if (!blob_path.empty()) {
        std::ifstream f(blob_path, std::ios::binary);
        const std::string data((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
        if (!f.is_open() || data.empty()) {
            error = "cannot read model " + blob_path;
            return false;
        }
        d.blob.assign((data.size() + 3) / 4, 0);  // 4-byte aligned, as the loader wants
        std::memcpy(d.blob.data(), data.data(), data.size());
        bytes = common::ConstByteSpan(reinterpret_cast<const uint8_t*>(d.blob.data()), data.size());
    }
    vision::ErrorText e;
    uint8_t* arena = reinterpret_cast<uint8_t*>(d.arena.data());
    arena += (16 - reinterpret_cast<uintptr_t>(arena) % 16) % 16;
    if (vision::loadModel(bytes, d.model, e) != common::Status::kOk ||
        d.engine.init(d.model, common::ByteSpan(arena, kArenaBytes), vision::kernels::bestKernels(), e) !=
            common::Status::kOk) {
        error = std::string("model: ") + e.text();
        return false;
    }
    if (d.pre.init(d.engine.inputInfo(), d.model.inputMean, d.model.inputStd) != common::Status::kOk ||
        d.decoder.init(d.model, vision::DecoderConfig{threshold, 0.45f}) != common::Status::kOk) {
        error = "model: preprocessing or the decoder refused its input or heads";
        return false;
    }
    if (engine == EngineKind::kOpenCv) {
        const vision::Shape in = d.engine.inputInfo().shape;
        hal::opencv::DnnConfig config;
        config.in_h = in.h;
        config.in_w = in.w;
        config.in_c = in.c;
        if (d.dnn.open(onnx.c_str(), config) != common::Status::kOk) {
            error = d.dnn.lastError();
            return false;
        }
        if (d.dnn.anchors() != d.model.numAnchors || d.dnn.classes() != d.model.numClasses) {
            error = "the ONNX model " + onnx + " does not match the blob's heads";
            return false;
        }
    }
    return true;
}

// The float heads go back onto the blob's head quantisation so the same decoder reads them.
bool Detector::Impl::runDnn(std::string& error) {
    const vision::TensorInfo& in = engine.inputInfo();
    const hal::TensorView view{engine.input().data(), engine.input().size(), hal::TensorType::kInt8,
                               in.scale, in.zeroPoint};
    if (dnn.submit(view) != common::Status::kOk) {
        error = "OpenCV DNN refused the input";
        return false;
    }
    hal::OutputSet out;
    hal::PollResult r;
    while ((r = dnn.poll(out)) == hal::PollResult::kPending) std::this_thread::yield();
    if (r != hal::PollResult::kReady) {
        error = dnn.lastError();
        return false;
    }
    const vision::TensorInfo& bi = model.tensors[model.boxTensor];
    const vision::TensorInfo& si = model.tensors[model.scoreTensor];
    boxes_q.resize(out.tensors[0].bytes / sizeof(float));
    scores_q.resize(out.tensors[1].bytes / sizeof(float));
    hal::opencv::quantise(static_cast<const float*>(out.tensors[0].data), boxes_q.size(), bi.scale,
                          bi.zeroPoint, boxes_q.data());
    hal::opencv::quantise(static_cast<const float*>(out.tensors[1].data), scores_q.size(), si.scale,
                          si.zeroPoint, scores_q.data());
    return true;
}

void Detector::Impl::place(const vision::Detection& det, uint32_t w, uint32_t h, std::vector<Box>& out) const {
    const vision::PixelBox p = pre.toFrame(det.box);
    Box b{p.xmin_px, p.ymin_px, p.xmax_px, p.ymax_px, det.score, model.classes[det.classId].name, -1.0f};
    if (b.class_name == "drone") {
        guidance::CameraParams cam;  // Pi Camera V2 field of view, at this image's size
        cam.width_px = static_cast<float>(w);
        cam.height_px = static_cast<float>(h);
        cam.cx_px = cam.width_px / 2.0f;
        cam.cy_px = cam.height_px / 2.0f;
        guidance::PositioningParams pos;
        pos.confidence_min = 0.0f;  // the detector's threshold already chose the boxes
        const guidance::BoxDetection bd{kDroneClass, det.score, b.x0 / cam.width_px, b.y0 / cam.height_px,
                                        b.x1 / cam.width_px, b.y1 / cam.height_px};
        const guidance::CameraMeasurement m = guidance::positionCorrected(bd, guidance::CameraModel(cam), pos);
        if (m.valid && m.range_valid) b.range_m = m.range_m;
    }
    out.push_back(b);
}

bool Detector::detect(const vision::ImageView& rgb, std::vector<Box>& out, std::string& error) {
    Impl& d = *m_impl;
    out.clear();
    if (d.pre.run(rgb, vision::Roi{}, d.engine.input()) != common::Status::kOk) {
        error = "preprocessing refused the image";
        return false;
    }
    common::FixedVector<vision::Detection, vision::kMaxDetections> dets;
    if (d.kind == EngineKind::kOpenCv) {
        if (!d.runDnn(error)) return false;
        d.decoder.decode(d.boxes_q.data(), d.scores_q.data(), dets);
    } else {
        d.engine.runToEnd();
        d.decoder.decode(d.engine.tensorData(d.model.boxTensor), d.engine.tensorData(d.model.scoreTensor), dets);
    }
    for (const vision::Detection& det : dets) d.place(det, rgb.width_px, rgb.height_px, out);
    return true;
}

}  // namespace kdetect
