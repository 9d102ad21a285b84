// SPDX-License-Identifier: MIT
#include "vision/SsdDecoder.hpp"

#include <cmath>
#include <vector>

#include "CppUTest/TestHarness.h"

using namespace vision;

namespace {
// A model with only what the decoder reads: anchors on a grid, box scale 0.1, score scale 0.1.
struct Fixture {
    Model model;
    std::vector<float> anchors;
    std::vector<int8_t> boxes, scores;
    explicit Fixture(uint32_t count, uint16_t classes = 3) {
        model.numAnchors = count;
        model.numClasses = classes;
        model.boxTensor = 0;
        model.scoreTensor = 1;
        model.tensors[0].scale = 0.1f;
        model.tensors[0].zeroPoint = 0;
        model.tensors[1].scale = 0.1f;
        model.tensors[1].zeroPoint = 0;
        const float v[4] = {0.1f, 0.1f, 0.2f, 0.2f};
        for (int k = 0; k < 4; ++k) model.variance[k] = v[k];
        for (uint32_t a = 0; a < count; ++a) {
            // 8 x 8 grid of 0.1-sized anchors, then repeats
            const float cy = 0.0625f + 0.125f * static_cast<float>((a / 8) % 8);
            const float cx = 0.0625f + 0.125f * static_cast<float>(a % 8);
            anchors.insert(anchors.end(), {cy, cx, 0.1f, 0.1f});
        }
        model.anchors = anchors.data();
        boxes.assign(size_t{count} * 4, 0);
        scores.assign(size_t{count} * classes, 0);
        for (uint32_t a = 0; a < count; ++a) scores[size_t{a} * classes] = 100;  // background
    }
    void object(uint32_t anchor, uint16_t cls, int8_t logit = 100) {
        scores[size_t{anchor} * model.numClasses] = 0;
        scores[size_t{anchor} * model.numClasses + cls] = logit;
    }
};
}  // namespace

TEST_GROUP(SsdDecoder){};

TEST(SsdDecoder, ZeroOffsetsGiveTheAnchorAndSoftmaxScores) {
    // GIVEN one anchor whose drone logit beats background by 10 (scale 0.1 -> 1.0)
    Fixture f(4);
    f.scores[0] = 90;
    f.scores[1] = 100;
    f.scores[2] = 0;
    SsdDecoder d;
    CHECK(d.init(f.model, DecoderConfig{0.5f, 0.45f}) == common::Status::kOk);
    common::FixedVector<Detection, kMaxDetections> out;
    d.decode(f.boxes.data(), f.scores.data(), out);
    // THEN one detection, box = anchor (0.0125..0.1125), p = e^1 / (e^1 + 1 + e^-9)
    LONGS_EQUAL(1, out.size());
    LONGS_EQUAL(1, out[0].classId);
    const float e1 = std::exp(1.0f);
    DOUBLES_EQUAL(e1 / (e1 + 1.0f + std::exp(-9.0f)), out[0].score, 1e-5);
    DOUBLES_EQUAL(0.0125, out[0].box.xmin, 1e-6);
    DOUBLES_EQUAL(0.1125, out[0].box.ymax, 1e-6);
}

TEST(SsdDecoder, OffsetsUseTheVariances) {
    Fixture f(1);
    f.object(0, 1);
    f.boxes = {10, 10, 0, 5};  // ty 1.0, tx 1.0, th 0, tw 0.5 after scale 0.1
    SsdDecoder d;
    CHECK(d.init(f.model, DecoderConfig{}) == common::Status::kOk);
    common::FixedVector<Detection, kMaxDetections> out;
    d.decode(f.boxes.data(), f.scores.data(), out);
    LONGS_EQUAL(1, out.size());
    // cy = cx = 1.0 * 0.1 * 0.1 + 0.0625; w = e^(0.5 * 0.2) * 0.1
    const float w = std::exp(0.1f) * 0.1f;
    DOUBLES_EQUAL(0.0725 - 0.05, out[0].box.ymin, 1e-6);
    DOUBLES_EQUAL(0.0725 - 0.5 * w, out[0].box.xmin, 1e-6);
    DOUBLES_EQUAL(0.0725 + 0.5 * w, out[0].box.xmax, 1e-6);
}

TEST(SsdDecoder, NmsIsPerClass) {
    // GIVEN anchors 64 and 0 coincide (the grid repeats); 1 is far away
    Fixture f(65);
    f.object(0, 1, 100);
    f.object(64, 1, 90);  // same place, same class, weaker: suppressed
    f.object(1, 1, 80);   // elsewhere: kept
    SsdDecoder d;
    CHECK(d.init(f.model, DecoderConfig{}) == common::Status::kOk);
    common::FixedVector<Detection, kMaxDetections> out;
    d.decode(f.boxes.data(), f.scores.data(), out);
    LONGS_EQUAL(2, out.size());
    LONGS_EQUAL(0, out[0].anchor);
    LONGS_EQUAL(1, out[1].anchor);
    // WHEN the weaker twin is another class THEN both survive
    f.scores[64 * 3 + 1] = 0;
    f.object(64, 2, 90);
    d.decode(f.boxes.data(), f.scores.data(), out);
    LONGS_EQUAL(3, out.size());
}

TEST(SsdDecoder, CapacityKeepsTheBestAndCountsDrops) {
    // GIVEN 300 separate strong anchors (more than the candidate store) with rising scores
    Fixture f(300, 2);
    for (uint32_t a = 0; a < 300; ++a) f.object(a, 1, static_cast<int8_t>(a % 64 + 10));
    SsdDecoder d;
    CHECK(d.init(f.model, DecoderConfig{0.5f, 0.99f}) == common::Status::kOk);
    common::FixedVector<Detection, kMaxDetections> out;
    d.decode(f.boxes.data(), f.scores.data(), out);
    // THEN the list is full, best first, and the overflow is reported
    LONGS_EQUAL(kMaxDetections, out.size());
    for (size_t i = 1; i < out.size(); ++i) CHECK(out[i - 1].score >= out[i].score);
    LONGS_EQUAL(300 - kMaxCandidates, d.droppedCandidates());
}

TEST(SsdDecoder, IouOfKnownBoxes) {
    DOUBLES_EQUAL(1.0 / 3.0, iou(Box{0, 0, 2, 1}, Box{1, 0, 3, 1}), 1e-6);
    DOUBLES_EQUAL(0.0, iou(Box{0, 0, 1, 1}, Box{2, 2, 3, 3}), 1e-9);
}

TEST(SsdDecoder, RejectsBadThresholds) {
    Fixture f(1);
    SsdDecoder d;
    CHECK(d.init(f.model, DecoderConfig{0.0f, 0.5f}) == common::Status::kInvalid);
    CHECK(d.init(f.model, DecoderConfig{0.5f, 1.5f}) == common::Status::kInvalid);
}
