// SPDX-License-Identifier: MIT
// OpenCvDnnDevice: opening (and refusing) targets, the submit/poll protocol, and the int8 input
// path (dequantise + HWC -> CHW) against the float one.
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "CppUTest/TestHarness.h"
#include "hal/opencv/OpenCvDnnDevice.hpp"

using hal::opencv::DnnConfig;
using hal::opencv::DnnTarget;
using hal::opencv::OpenCvDnnDevice;

namespace {
// The default model's input, which DnnConfig's defaults name.
constexpr size_t kInputElements = size_t{DnnConfig{}.in_h} * DnnConfig{}.in_w * DnnConfig{}.in_c;
constexpr float kInputScale = 1.0f / 128.0f;
constexpr int32_t kInputZero = 3;

std::vector<int8_t> patternInput() {
    std::vector<int8_t> q(kInputElements);
    uint32_t seed = 7;
    for (int8_t& v : q) {
        seed = seed * 1664525u + 1013904223u;
        v = static_cast<int8_t>(static_cast<int32_t>(seed >> 24) - 128);
    }
    return q;
}

hal::PollResult waitDone(OpenCvDnnDevice& dev, hal::OutputSet& out) {
    hal::PollResult r;
    while ((r = dev.poll(out)) == hal::PollResult::kPending) std::this_thread::yield();
    return r;
}

std::vector<float> copyOut(const hal::TensorView& v) {
    const float* p = static_cast<const float*>(v.data);
    return std::vector<float>(p, p + v.bytes / sizeof(float));
}
}  // namespace

TEST_GROUP(OpenCvDnnDevice){};

TEST(OpenCvDnnDevice, MyriadOnAHostWithoutAnNcs2FailsCleanlyAtOpen) {
    // GIVEN this host (Debian OpenCV without OpenVINO, no stick) WHEN the NCS2 is asked for
    OpenCvDnnDevice dev;
    DnnConfig config;
    config.target = DnnTarget::kMyriadFp16;
    const common::Status s = dev.open(KESTREL_DEFAULT_ONNX, config);
    // THEN open refuses with a reason the firmware can log, and the device stays unusable
    CHECK(s == common::Status::kUnsupported);
    CHECK(std::strstr(dev.lastError(), "MYRIAD") != nullptr);
    CHECK_FALSE(dev.isOpen());
    int8_t in[kInputElements] = {};
    CHECK(dev.submit(hal::TensorView{in, sizeof in, hal::TensorType::kInt8, kInputScale, 0}) ==
          common::Status::kNotOpen);
    hal::OutputSet out;
    CHECK(dev.poll(out) == hal::PollResult::kIdle);
}

TEST(OpenCvDnnDevice, AMissingModelFileIsNotOpenAndNamed) {
    OpenCvDnnDevice dev;
    CHECK(dev.open("build/no-such-model.onnx", DnnConfig{}) == common::Status::kNotOpen);
    CHECK(std::strstr(dev.lastError(), "build/no-such-model.onnx") != nullptr);
}

TEST(OpenCvDnnDevice, SubmitPollReadyOnceThenIdle) {
    OpenCvDnnDevice dev;
    CHECK(dev.open(KESTREL_DEFAULT_ONNX, DnnConfig{}) == common::Status::kOk);
    hal::OutputSet out;
    CHECK(dev.poll(out) == hal::PollResult::kIdle);  // nothing submitted yet
    std::vector<int8_t> q = patternInput();
    CHECK(dev.submit(hal::TensorView{q.data(), q.size(), hal::TensorType::kInt8, kInputScale,
                                     kInputZero}) == common::Status::kOk);
    CHECK(waitDone(dev, out) == hal::PollResult::kReady);
    LONGS_EQUAL(2, out.count);
    CHECK(out.tensors[0].type == hal::TensorType::kFloat32);
    LONGS_EQUAL(dev.anchors() * 4 * sizeof(float), out.tensors[0].bytes);
    LONGS_EQUAL(dev.anchors() * dev.classes() * sizeof(float), out.tensors[1].bytes);
    CHECK(dev.poll(out) == hal::PollResult::kIdle);  // a result is handed out once
}

TEST(OpenCvDnnDevice, InputsOfTheWrongSizeAreRefused) {
    OpenCvDnnDevice dev;
    CHECK(dev.open(KESTREL_DEFAULT_ONNX, DnnConfig{}) == common::Status::kOk);
    std::vector<int8_t> q(kInputElements - 1);
    CHECK(dev.submit(hal::TensorView{q.data(), q.size(), hal::TensorType::kInt8, kInputScale, 0}) ==
          common::Status::kInvalid);
    std::vector<float> f(kInputElements);
    CHECK(dev.submit(hal::TensorView{f.data(), kInputElements, hal::TensorType::kFloat32, 1.0f, 0}) ==
          common::Status::kInvalid);  // bytes, not elements
    hal::OutputSet out;
    CHECK(dev.poll(out) == hal::PollResult::kIdle);
}

TEST(OpenCvDnnDevice, Int8InputIsDequantisedAndTransposedLikeTheFloatInput) {
    // GIVEN an int8 HWC input and the same values as float NCHW, computed here
    OpenCvDnnDevice dev;
    CHECK(dev.open(KESTREL_DEFAULT_ONNX, DnnConfig{}) == common::Status::kOk);
    const std::vector<int8_t> q = patternInput();
    std::vector<float> f(kInputElements);
    const size_t plane = kInputElements / 3;
    for (size_t i = 0; i < plane; ++i)
        for (size_t c = 0; c < 3; ++c)
            f[c * plane + i] = kInputScale * static_cast<float>(q[i * 3 + c] - kInputZero);
    // WHEN both are run THEN the outputs are identical
    hal::OutputSet out;
    CHECK(dev.submit(hal::TensorView{const_cast<int8_t*>(q.data()), q.size(), hal::TensorType::kInt8,
                                     kInputScale, kInputZero}) == common::Status::kOk);
    CHECK(waitDone(dev, out) == hal::PollResult::kReady);
    const std::vector<float> from_int8 = copyOut(out.tensors[0]);
    CHECK(dev.submit(hal::TensorView{f.data(), f.size() * sizeof(float), hal::TensorType::kFloat32,
                                     1.0f, 0}) == common::Status::kOk);
    CHECK(waitDone(dev, out) == hal::PollResult::kReady);
    const std::vector<float> from_float = copyOut(out.tensors[0]);
    CHECK(from_int8 == from_float);
    // and a different input gives different boxes, so the comparison above means something
    f[0] += 1.0f;
    f[plane * 2 + 5000] -= 1.0f;
    CHECK(dev.submit(hal::TensorView{f.data(), f.size() * sizeof(float), hal::TensorType::kFloat32,
                                     1.0f, 0}) == common::Status::kOk);
    CHECK(waitDone(dev, out) == hal::PollResult::kReady);
    CHECK(copyOut(out.tensors[0]) != from_float);
}

TEST(OpenCvDnnDevice, AFailureInFlightIsReportedOnceAndNamed) {
    // GIVEN a device that fails from its second forward pass on (the stick pulled out)
    OpenCvDnnDevice dev;
    DnnConfig config;
    config.fail_after_forwards = 1;
    CHECK(dev.open(KESTREL_DEFAULT_ONNX, config) == common::Status::kOk);
    std::vector<int8_t> q = patternInput();
    const hal::TensorView in{q.data(), q.size(), hal::TensorType::kInt8, kInputScale, 0};
    hal::OutputSet out;
    CHECK(dev.submit(in) == common::Status::kOk);
    CHECK(waitDone(dev, out) == hal::PollResult::kReady);
    // WHEN the next inference fails THEN poll says kError once, with the reason, then kIdle
    CHECK(dev.submit(in) == common::Status::kOk);
    CHECK(waitDone(dev, out) == hal::PollResult::kError);
    CHECK(std::strstr(dev.lastError(), "forward failed") != nullptr);
    CHECK(dev.poll(out) == hal::PollResult::kIdle);
}
