// SPDX-License-Identifier: MIT
#include "vision/test/BlobBuilder.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "vision/Crc32.hpp"
#include "vision/ModelFormat.hpp"

namespace vision::test {

void put16(std::vector<uint8_t>& b, size_t at, uint16_t v) {
    b[at] = static_cast<uint8_t>(v);
    b[at + 1] = static_cast<uint8_t>(v >> 8);
}
void put32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
    for (int k = 0; k < 4; ++k) b[at + k] = static_cast<uint8_t>(v >> (8 * k));
}
namespace {
void putF(std::vector<uint8_t>& b, size_t at, float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    put32(b, at, u);
}
size_t append32(std::vector<uint8_t>& b, const std::vector<int32_t>& v) {
    while (b.size() % 4) b.push_back(0);
    const size_t at = b.size();
    b.resize(at + 4 * v.size());
    for (size_t i = 0; i < v.size(); ++i) put32(b, at + 4 * i, static_cast<uint32_t>(v[i]));
    return v.empty() ? 0 : at;
}
void quantize(double real, int32_t& mult, int32_t& shift) {
    int exp = 0;
    const double frac = std::frexp(real, &exp);
    int64_t q = std::llround(frac * 2147483648.0);
    if (q == (int64_t{1} << 31)) { q /= 2; ++exp; }
    mult = static_cast<int32_t>(q);
    shift = exp;
}
}  // namespace

void refreshCrc(std::vector<uint8_t>& blob) {
    put32(blob, 8, static_cast<uint32_t>(blob.size()));
    put32(blob, blob.size() - 4, crc32(blob.data(), blob.size() - 4));
}

uint32_t BlobBuilder::next() {
    m_state = m_state * 1664525u + 1013904223u;
    return m_state >> 8;
}

uint16_t BlobBuilder::tensor(uint16_t h, uint16_t w, uint16_t c, float scale, int32_t zp) {
    m_tensors.push_back({h, w, c, scale, zp});
    return static_cast<uint16_t>(m_tensors.size() - 1);
}

void BlobBuilder::conv(uint16_t in, uint16_t out, uint8_t kernel, uint8_t stride, bool relu6) {
    LayerSpec s;
    s.op = 1; s.kernel = kernel; s.stride = stride; s.inputs = {in}; s.output = out;
    const size_t inC = m_tensors[in].c, outC = m_tensors[out].c;
    const size_t dot = size_t{kernel} * kernel * inC;
    for (size_t i = 0; i < dot * outC; ++i) s.weights.push_back(static_cast<int8_t>(int(next() % 255) - 127));
    s.quant.resize(2 * outC);
    for (size_t c = 0; c < outC; ++c) {
        s.bias.push_back(static_cast<int32_t>(next() % 20001) - 10000);
        const double real = 0.5 / (std::sqrt(double(dot)) * 73.0) * (0.7 + (next() % 100) / 140.0);
        quantize(real, s.quant[c], s.quant[outC + c]);
    }
    if (relu6) { s.actMin = static_cast<int8_t>(m_tensors[out].zeroPoint); s.actMax = 127; }
    m_layers.push_back(s);
}

void BlobBuilder::depthwise(uint16_t in, uint16_t out, uint8_t kernel, uint8_t stride, bool relu6) {
    conv(in, out, kernel, stride, relu6);
    LayerSpec& s = m_layers.back();
    s.op = 2;
    s.weights.resize(size_t{kernel} * kernel * m_tensors[out].c);
    const size_t c = m_tensors[out].c;
    for (size_t ch = 0; ch < c; ++ch) {
        const double real = 0.5 / (3.0 * 73.0) * (0.7 + (next() % 100) / 140.0);
        quantize(real, s.quant[ch], s.quant[c + ch]);
    }
}

void BlobBuilder::add(uint16_t a, uint16_t b, uint16_t out) {
    LayerSpec s;
    s.op = 3; s.inputs = {a, b}; s.output = out;
    const double sa = m_tensors[a].scale, sb = m_tensors[b].scale, so = m_tensors[out].scale;
    const double twiceMax = 2.0 * std::max(sa, sb);
    s.quant.resize(7);
    s.quant[0] = 20;
    quantize(sa / twiceMax, s.quant[1], s.quant[2]);
    quantize(sb / twiceMax, s.quant[3], s.quant[4]);
    quantize(twiceMax / (double(1 << 20) * so), s.quant[5], s.quant[6]);
    m_layers.push_back(s);
}

void BlobBuilder::concat(const std::vector<uint16_t>& inputs, uint16_t out, uint8_t axis) {
    LayerSpec s;
    s.op = 4; s.inputs = inputs; s.output = out; s.axis = axis;
    for (uint16_t in : inputs) {
        int32_t m, sh;
        quantize(double(m_tensors[in].scale) / m_tensors[out].scale, m, sh);
        s.quant.push_back(m);
        s.quant.push_back(sh);
    }
    m_layers.push_back(s);
}

void BlobBuilder::reshape(uint16_t in, uint16_t out) {
    LayerSpec s;
    s.op = 5; s.inputs = {in}; s.output = out;
    m_layers.push_back(s);
}

void BlobBuilder::upsample(uint16_t in, uint16_t out) {
    LayerSpec s;
    s.op = 6; s.inputs = {in}; s.output = out;
    m_layers.push_back(s);
}

BlobBuilder BlobBuilder::upsampling(uint16_t h, uint16_t w, uint16_t out_h, uint16_t out_w) {
    BlobBuilder m;
    const uint16_t in = m.tensor(h, w, 4, 0.05f, 3);
    const uint16_t up = m.tensor(out_h, out_w, 4, 0.05f, 3);
    const uint16_t score = m.tensor(out_h, out_w, 2, 0.1f, 0);
    const uint16_t boxes = m.tensor(static_cast<uint16_t>(out_h * out_w), 1, 4, 0.05f, 3);
    const uint16_t scores = m.tensor(static_cast<uint16_t>(out_h * out_w), 1, 2, 0.1f, 0);
    m.upsample(in, up);
    m.conv(up, score, 1, 1);
    m.reshape(up, boxes);
    m.reshape(score, scores);
    m.io(in, boxes, scores, 2);
    return m;
}

void BlobBuilder::io(uint16_t input, uint16_t box, uint16_t score, uint16_t classes) {
    m_input = input; m_box = box; m_score = score; m_classes = classes;
}

uint64_t BlobBuilder::macs() const {
    uint64_t total = 0;
    for (const LayerSpec& l : m_layers) {
        const TensorSpec& o = m_tensors[l.output];
        const uint64_t px = uint64_t{o.h} * o.w * o.c * l.kernel * l.kernel;
        if (l.op == 1) total += px * m_tensors[l.inputs[0]].c;
        if (l.op == 2) total += px;
    }
    return total;
}

std::vector<uint8_t> BlobBuilder::build() const {
    using namespace vision::format;
    const TensorSpec& box = m_tensors[m_box];
    const uint32_t anchors = uint32_t{box.h} * box.w * box.c / 4;
    std::vector<uint8_t> b(kHeaderBytes, 0);
    const size_t tensorOff = b.size();
    b.resize(tensorOff + kTensorRecordBytes * m_tensors.size());
    for (size_t i = 0; i < m_tensors.size(); ++i) {
        const size_t r = tensorOff + i * kTensorRecordBytes;
        const TensorSpec& t = m_tensors[i];
        put16(b, r, t.h); put16(b, r + 2, t.w); put16(b, r + 4, t.c);
        putF(b, r + 8, t.scale); put32(b, r + 12, static_cast<uint32_t>(t.zeroPoint));
    }
    const size_t layerOff = b.size();
    b.resize(layerOff + kLayerRecordBytes * m_layers.size());
    const size_t anchorOff = b.size();
    b.resize(anchorOff + kAnchorRecordBytes * anchors);
    for (uint32_t i = 0; i < anchors; ++i) {
        putF(b, anchorOff + 16 * i, ((i * 7) % 10 + 0.5f) / 10.0f);
        putF(b, anchorOff + 16 * i + 4, ((i * 3) % 10 + 0.5f) / 10.0f);
        putF(b, anchorOff + 16 * i + 8, 0.2f);
        putF(b, anchorOff + 16 * i + 12, 0.2f);
    }
    const size_t classOff = b.size();
    b.resize(classOff + kClassRecordBytes * m_classes);
    for (size_t c = 0; c < m_classes; ++c) {
        const std::string name = c == 0 ? "background" : "class" + std::to_string(c);
        std::memcpy(&b[classOff + 24 * c], name.c_str(), name.size());
        putF(b, classOff + 24 * c + 16, 0.3f * float(c));
        putF(b, classOff + 24 * c + 20, 0.1f * float(c));
    }
    for (size_t i = 0; i < m_layers.size(); ++i) {
        const LayerSpec& l = m_layers[i];
        const size_t w = b.size();
        b.insert(b.end(), reinterpret_cast<const uint8_t*>(l.weights.data()),
                 reinterpret_cast<const uint8_t*>(l.weights.data()) + l.weights.size());
        const size_t bias = append32(b, l.bias);
        const size_t quant = append32(b, l.quant);
        const size_t r = layerOff + i * kLayerRecordBytes;
        b[r] = l.op; b[r + 1] = l.kernel; b[r + 2] = l.stride;
        b[r + 3] = static_cast<uint8_t>(l.inputs.size()); b[r + 4] = l.axis;
        b[r + 5] = static_cast<uint8_t>(l.actMin); b[r + 6] = static_cast<uint8_t>(l.actMax);
        for (size_t k = 0; k < l.inputs.size() && k < 8; ++k) put16(b, r + 8 + 2 * k, l.inputs[k]);
        put16(b, r + 24, l.output);
        put32(b, r + 28, l.weights.empty() ? 0 : static_cast<uint32_t>(w));
        put32(b, r + 32, static_cast<uint32_t>(l.weights.size()));
        put32(b, r + 36, static_cast<uint32_t>(bias));
        put32(b, r + 40, static_cast<uint32_t>(l.bias.size()));
        put32(b, r + 44, static_cast<uint32_t>(quant));
        put32(b, r + 48, static_cast<uint32_t>(l.quant.size()));
    }
    while (b.size() % 4) b.push_back(0);
    b.resize(b.size() + kCrcBytes);
    put32(b, 0, kMagic);
    put16(b, 4, m_version);
    put16(b, 6, kHeaderBytes);
    put16(b, 12, static_cast<uint16_t>(m_tensors.size()));
    put16(b, 14, static_cast<uint16_t>(m_layers.size()));
    put16(b, 16, m_input); put16(b, 18, m_box); put16(b, 20, m_score); put16(b, 22, m_classes);
    put32(b, 24, anchors);
    put32(b, 28, static_cast<uint32_t>(tensorOff)); put32(b, 32, static_cast<uint32_t>(layerOff));
    put32(b, 36, static_cast<uint32_t>(anchorOff)); put32(b, 40, static_cast<uint32_t>(classOff));
    putF(b, 44, 0.1f); putF(b, 48, 0.1f); putF(b, 52, 0.2f); putF(b, 56, 0.2f);
    putF(b, 60, 127.5f); putF(b, 64, 127.5f);
    put32(b, 68, static_cast<uint32_t>(macs()));
    const TensorSpec& in = m_tensors[m_input];
    put16(b, 72, in.h); put16(b, 74, in.w); put16(b, 76, in.c);
    refreshCrc(b);
    return b;
}

BlobBuilder BlobBuilder::smallSsd(uint32_t seed) {
    BlobBuilder m;
    m.m_state = seed;
    const float r6 = 6.0f / 255.0f;
    const uint16_t in = m.tensor(12, 16, 3, 1.0f / 128, 0);
    const uint16_t t1 = m.tensor(6, 8, 8, r6, -128);
    const uint16_t t2 = m.tensor(6, 8, 8, r6, -128);
    const uint16_t t3 = m.tensor(6, 8, 8, 0.05f, 3);
    const uint16_t t4 = m.tensor(6, 8, 8, 0.04f, -2);
    const uint16_t cat = m.tensor(6, 8, 16, 0.06f, 0);
    const uint16_t mix = m.tensor(6, 8, 8, 0.05f, 5);
    const uint16_t t5 = m.tensor(6, 8, 8, 0.07f, 1);
    const uint16_t t6 = m.tensor(3, 4, 8, r6, -128);
    m.conv(in, t1, 3, 2, true);
    m.depthwise(t1, t2, 3, 1, true);
    m.conv(t2, t3, 1, 1);
    m.conv(t1, t4, 1, 1);
    m.concat({t3, t4}, cat, 2);
    m.conv(cat, mix, 1, 1);
    m.add(mix, t4, t5);
    m.depthwise(t5, t6, 3, 2, true);
    const uint16_t boxA = m.tensor(6, 8, 4, 0.03f, 0), scoreA = m.tensor(6, 8, 2, 0.1f, -10);
    const uint16_t boxB = m.tensor(3, 4, 4, 0.03f, 0), scoreB = m.tensor(3, 4, 2, 0.12f, 4);
    m.conv(t5, boxA, 1, 1);
    m.conv(t5, scoreA, 1, 1);
    m.conv(t6, boxB, 3, 1);
    m.conv(t6, scoreB, 1, 1);
    const uint16_t rbA = m.tensor(48, 1, 4, 0.03f, 0), rbB = m.tensor(12, 1, 4, 0.03f, 0);
    const uint16_t rsA = m.tensor(48, 1, 2, 0.1f, -10), rsB = m.tensor(12, 1, 2, 0.12f, 4);
    m.reshape(boxA, rbA);
    m.reshape(boxB, rbB);
    m.reshape(scoreA, rsA);
    m.reshape(scoreB, rsB);
    const uint16_t boxes = m.tensor(60, 1, 4, 0.03f, 0), scores = m.tensor(60, 1, 2, 0.11f, 0);
    m.concat({rbA, rbB}, boxes, 0);
    m.concat({rsA, rsB}, scores, 0);
    m.io(in, boxes, scores, 2);
    return m;
}

}  // namespace vision::test
