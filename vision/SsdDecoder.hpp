// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/FixedVector.hpp"
#include "common/Status.hpp"
#include "vision/Model.hpp"

namespace vision {

// Normalised model-input coordinates: 0..1 left to right, top to bottom.
struct Box {
    float xmin = 0.0f;
    float ymin = 0.0f;
    float xmax = 0.0f;
    float ymax = 0.0f;
};

struct Detection {
    Box box;
    float score = 0.0f;    // softmax probability of classId
    uint16_t classId = 0;  // >= 1; 0 is background
    uint32_t anchor = 0;
};

constexpr size_t kMaxDetections = 32;    // what one frame reports, after NMS
constexpr size_t kMaxCandidates = 256;   // best-scoring boxes kept before NMS

struct DecoderConfig {
    float scoreThreshold = 0.5f;
    float iouThreshold = 0.45f;  // per-class NMS: a box overlapping a kept one more is dropped
};

float iou(const Box& a, const Box& b) noexcept;

// SSD post-processing on the engine's raw int8 heads: softmax scores (class 0 background),
// threshold, box decoding against the model's anchors with its variances, per-class greedy
// NMS into a fixed-capacity list. All buffers are members; nothing allocates.
class SsdDecoder {
public:
    [[nodiscard]] common::Status init(const Model& model, const DecoderConfig& config) noexcept;

    // boxes: [anchors][4] (ty, tx, th, tw); scores: [anchors][classes] logits, both int8 with
    // the model's quantisation. Replaces `out` with at most out.capacity() detections, best first.
    void decode(const int8_t* boxes, const int8_t* scores,
                common::IFixedVector<Detection>& out) noexcept;

    // Candidates over kMaxCandidates pushed out by better ones in the last decode.
    uint32_t droppedCandidates() const noexcept { return m_dropped; }

private:
    struct Candidate {
        float score;
        uint32_t anchor;
        uint16_t classId;
    };
    void collect(const int8_t* scores) noexcept;
    void offer(float score, uint32_t anchor, uint16_t classId) noexcept;
    Box decodeBox(const int8_t* boxes, uint32_t anchor) const noexcept;

    const Model* m_model = nullptr;
    DecoderConfig m_config;
    float m_expNegative[256] = {};  // exp(-scale * d): softmax from int8 logit differences
    float m_boxScale = 0.0f;
    int32_t m_boxZeroPoint = 0;
    Candidate m_candidates[kMaxCandidates] = {};
    size_t m_count = 0;
    uint32_t m_dropped = 0;
};

}  // namespace vision
