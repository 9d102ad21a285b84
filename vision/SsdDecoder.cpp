// SPDX-License-Identifier: MIT
#include "vision/SsdDecoder.hpp"

#include <cmath>
#include <cstring>

namespace vision {

using common::Status;

namespace {
constexpr float kMaxLogSize = 4.0f;  // exp() argument cap for box sizes (e^4 = 55x an anchor)

float clamp01(float v) noexcept { return v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v); }
}  // namespace

float iou(const Box& a, const Box& b) noexcept {
    const float ix = std::fmin(a.xmax, b.xmax) - std::fmax(a.xmin, b.xmin);
    const float iy = std::fmin(a.ymax, b.ymax) - std::fmax(a.ymin, b.ymin);
    if (ix <= 0.0f || iy <= 0.0f) return 0.0f;
    const float inter = ix * iy;
    const float areaA = (a.xmax - a.xmin) * (a.ymax - a.ymin);
    const float areaB = (b.xmax - b.xmin) * (b.ymax - b.ymin);
    const float uni = areaA + areaB - inter;
    return uni > 0.0f ? inter / uni : 0.0f;
}

Status SsdDecoder::init(const Model& model, const DecoderConfig& config) noexcept {
    if (!(config.scoreThreshold > 0.0f && config.scoreThreshold <= 1.0f) ||
        !(config.iouThreshold > 0.0f && config.iouThreshold <= 1.0f))
        return Status::kInvalid;
    m_model = &model;
    m_config = config;
    const float scale = model.tensors[model.scoreTensor].scale;
    for (int d = 0; d < 256; ++d) m_expNegative[d] = std::exp(-scale * static_cast<float>(d));
    m_boxScale = model.tensors[model.boxTensor].scale;
    m_boxZeroPoint = model.tensors[model.boxTensor].zeroPoint;
    return Status::kOk;
}

void SsdDecoder::offer(float score, uint32_t anchor, uint16_t classId) noexcept {
    if (m_count < kMaxCandidates) {
        m_candidates[m_count++] = Candidate{score, anchor, classId};
        return;
    }
    ++m_dropped;  // full: the weakest candidate makes way if the new one is better
    size_t weakest = 0;
    for (size_t i = 1; i < m_count; ++i)
        if (m_candidates[i].score < m_candidates[weakest].score) weakest = i;
    if (m_candidates[weakest].score < score) m_candidates[weakest] = Candidate{score, anchor, classId};
}

void SsdDecoder::collect(const int8_t* scores) noexcept {
    const uint16_t classes = m_model->numClasses;
    for (uint32_t a = 0; a < m_model->numAnchors; ++a) {
        const int8_t* logits = scores + static_cast<size_t>(a) * classes;
        int32_t top = logits[0];
        for (uint16_t c = 1; c < classes; ++c) top = logits[c] > top ? logits[c] : top;
        if (top == logits[0] && classes > 1) {
            // background is (one of) the best: no class can reach a probability above 1/2
            if (m_config.scoreThreshold > 0.5f) continue;
        }
        float sum = 0.0f;
        for (uint16_t c = 0; c < classes; ++c) sum += m_expNegative[top - logits[c]];
        for (uint16_t c = 1; c < classes; ++c) {
            const float p = m_expNegative[top - logits[c]] / sum;
            if (p >= m_config.scoreThreshold) offer(p, a, c);
        }
    }
}

Box SsdDecoder::decodeBox(const int8_t* boxes, uint32_t anchor) const noexcept {
    const int8_t* q = boxes + static_cast<size_t>(anchor) * 4;
    float t[4];
    for (size_t k = 0; k < 4; ++k) t[k] = m_boxScale * static_cast<float>(q[k] - m_boxZeroPoint);
    float anchorBox[4];  // cy, cx, h, w
    std::memcpy(anchorBox, m_model->anchors + static_cast<size_t>(anchor) * 4, sizeof anchorBox);
    const float* v = m_model->variance;
    const float cy = t[0] * v[0] * anchorBox[2] + anchorBox[0];
    const float cx = t[1] * v[1] * anchorBox[3] + anchorBox[1];
    const float h = std::exp(std::fmin(t[2] * v[2], kMaxLogSize)) * anchorBox[2];
    const float w = std::exp(std::fmin(t[3] * v[3], kMaxLogSize)) * anchorBox[3];
    return Box{clamp01(cx - 0.5f * w), clamp01(cy - 0.5f * h), clamp01(cx + 0.5f * w),
               clamp01(cy + 0.5f * h)};
}

void SsdDecoder::decode(const int8_t* boxes, const int8_t* scores,
                        common::IFixedVector<Detection>& out) noexcept {
    out.clear();
    m_count = 0;
    m_dropped = 0;
    collect(scores);
    // Best first (insertion sort: at most kMaxCandidates, mostly few).
    for (size_t i = 1; i < m_count; ++i) {
        const Candidate c = m_candidates[i];
        size_t j = i;
        for (; j > 0 && m_candidates[j - 1].score < c.score; --j) m_candidates[j] = m_candidates[j - 1];
        m_candidates[j] = c;
    }
    for (size_t i = 0; i < m_count && !out.full(); ++i) {
        const Candidate& c = m_candidates[i];
        const Box box = decodeBox(boxes, c.anchor);
        bool suppressed = false;
        for (const Detection& kept : out)
            if (kept.classId == c.classId && iou(kept.box, box) > m_config.iouThreshold) {
                suppressed = true;
                break;
            }
        if (!suppressed)
            (void)out.push(Detection{box, c.score, c.classId, c.anchor});
    }
}

}  // namespace vision
