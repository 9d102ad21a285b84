// SPDX-License-Identifier: MIT
#include "vision/ModelLoader.hpp"

#include <cmath>
#include <cstring>

#include "vision/Crc32.hpp"
#include "vision/ModelFormat.hpp"

namespace vision {
namespace {

using common::Status;

uint16_t rd16(const uint8_t* p) noexcept {
    return static_cast<uint16_t>(p[0] | (p[1] << 8));
}
uint32_t rd32(const uint8_t* p) noexcept {
    return static_cast<uint32_t>(p[0]) | (static_cast<uint32_t>(p[1]) << 8) |
           (static_cast<uint32_t>(p[2]) << 16) | (static_cast<uint32_t>(p[3]) << 24);
}
float rdf32(const uint8_t* p) noexcept {
    const uint32_t bits = rd32(p);
    float f = 0.0f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

Status fail(ErrorText& e, const char* what) noexcept {
    e.add(what);
    return Status::kInvalid;
}

// A table of `count` records of `recordBytes` at `offset` must lie inside the body.
bool tableFits(uint32_t offset, uint64_t count, size_t recordBytes, size_t bodyBytes) noexcept {
    if (offset % 4u != 0 || offset < format::kHeaderBytes) return false;
    const uint64_t end = static_cast<uint64_t>(offset) + count * recordBytes;
    return end <= bodyBytes;
}

Status readTensors(const uint8_t* blob, uint32_t offset, Model& m, ErrorText& e) noexcept {
    for (size_t i = 0; i < m.numTensors; ++i) {
        const uint8_t* r = blob + offset + i * format::kTensorRecordBytes;
        TensorInfo& t = m.tensors[i];
        t.shape = Shape{rd16(r), rd16(r + 2), rd16(r + 4)};
        t.scale = rdf32(r + 8);
        t.zeroPoint = static_cast<int32_t>(rd32(r + 12));
        const bool scaleOk = std::isfinite(t.scale) && t.scale > 0.0f;
        const uint64_t elements = uint64_t{t.shape.h} * t.shape.w * t.shape.c;
        if (elements == 0 || elements > kMaxTensorElements || !scaleOk || t.zeroPoint < -128 ||
            t.zeroPoint > 127) {
            e.add("tensor ").addNumber(i).add(": empty or over 16 Mi elements, bad scale or zero point");
            return Status::kInvalid;
        }
    }
    return Status::kOk;
}

void readLayer(const uint8_t* r, LayerInfo& l, detail::LayerOffsets& o) noexcept {
    l.op = static_cast<OpType>(r[0]);
    l.kernel = r[1];
    l.stride = r[2];
    l.numInputs = r[3];
    l.axis = r[4];
    l.actMin = static_cast<int8_t>(r[5]);
    l.actMax = static_cast<int8_t>(r[6]);
    for (size_t k = 0; k < kMaxLayerInputs; ++k) l.inputs[k] = rd16(r + 8 + 2 * k);
    l.output = rd16(r + 24);
    // Pointers are formed only once validateLayer has checked the ranges.
    o.weights = rd32(r + 28);
    l.weightsCount = rd32(r + 32);
    o.bias = rd32(r + 36);
    l.biasCount = rd32(r + 40);
    o.quant = rd32(r + 44);
    l.quantCount = rd32(r + 48);
}

Status readClasses(const uint8_t* blob, uint32_t offset, Model& m) noexcept {
    for (size_t i = 0; i < m.numClasses; ++i) {
        const uint8_t* r = blob + offset + i * format::kClassRecordBytes;
        ClassInfo& c = m.classes[i];
        std::memcpy(c.name, r, kClassNameBytes);
        c.name[kClassNameBytes - 1] = '\0';
        c.width_m = rdf32(r + 16);
        c.height_m = rdf32(r + 20);
        if (!std::isfinite(c.width_m) || !std::isfinite(c.height_m) || c.width_m < 0.0f ||
            c.height_m < 0.0f)
            return Status::kInvalid;
    }
    return Status::kOk;
}

Status checkHeader(const uint8_t* b, size_t size, ErrorText& e) noexcept {
    if (size < format::kHeaderBytes + format::kCrcBytes) {
        e.add("blob truncated: ").addNumber(size).add(" bytes, a header needs ");
        e.addNumber(format::kHeaderBytes + format::kCrcBytes);
        return Status::kInvalid;
    }
    if (rd32(b) != format::kMagic) return fail(e, "not a kestrel model (bad magic)");
    const uint16_t version = rd16(b + 4);
    if (version != format::kVersion) {
        e.add("unsupported model version ").addNumber(version).add(" (reader knows 1)");
        return Status::kUnsupported;
    }
    if (rd16(b + 6) != format::kHeaderBytes) return fail(e, "bad header size");
    const uint32_t total = rd32(b + 8);
    if (total != size) {
        e.add("blob size ").addNumber(size).add(" differs from header's ").addNumber(total);
        return Status::kInvalid;
    }
    const uint32_t stored = rd32(b + size - format::kCrcBytes);
    if (crc32(b, size - format::kCrcBytes) != stored) return fail(e, "CRC mismatch (corrupted)");
    return Status::kOk;
}


// Table offsets from the header, checked before any table is read.
struct Tables {
    uint32_t tensors = 0, layers = 0, anchors = 0, classes = 0, declaredMacs = 0;
};

Status readCounts(const uint8_t* b, size_t body, Model& m, Tables& t, ErrorText& e) noexcept {
    m.version = rd16(b + 4);
    m.numTensors = rd16(b + 12);
    m.numLayers = rd16(b + 14);
    m.inputTensor = rd16(b + 16);
    m.boxTensor = rd16(b + 18);
    m.scoreTensor = rd16(b + 20);
    m.numClasses = rd16(b + 22);
    m.numAnchors = rd32(b + 24);
    t = Tables{rd32(b + 28), rd32(b + 32), rd32(b + 36), rd32(b + 40), rd32(b + 68)};
    for (size_t k = 0; k < 4; ++k) m.variance[k] = rdf32(b + 44 + 4 * k);
    m.inputMean = rdf32(b + 60);
    m.inputStd = rdf32(b + 64);
    if (m.numTensors == 0 || m.numTensors > kMaxTensors || m.numLayers == 0 ||
        m.numLayers > kMaxLayers) {
        e.add("tensor/layer count out of range (").addNumber(m.numTensors).add(", ");
        e.addNumber(m.numLayers).add("; limits 256)");
        return Status::kInvalid;
    }
    if (m.numClasses < 2 || m.numClasses > kMaxClasses) return fail(e, "class count not 2..8");
    if (!tableFits(t.tensors, m.numTensors, format::kTensorRecordBytes, body) ||
        !tableFits(t.layers, m.numLayers, format::kLayerRecordBytes, body) ||
        !tableFits(t.anchors, m.numAnchors, format::kAnchorRecordBytes, body) ||
        !tableFits(t.classes, m.numClasses, format::kClassRecordBytes, body))
        return fail(e, "a table lies outside the blob or is misaligned");
    for (size_t k = 0; k < 4; ++k)
        if (!std::isfinite(m.variance[k]) || m.variance[k] <= 0.0f)
            return fail(e, "box variances must be positive");
    if (!std::isfinite(m.inputMean) || !std::isfinite(m.inputStd) || m.inputStd <= 0.0f)
        return fail(e, "input normalisation must be finite with std > 0");
    return Status::kOk;
}

Status checkHeads(const Model& m, const bool* produced, ErrorText& e) noexcept {
    if (!produced[m.boxTensor] || !produced[m.scoreTensor] || m.boxTensor == m.inputTensor ||
        m.scoreTensor == m.inputTensor)
        return fail(e, "box or score tensor is never computed");
    const TensorInfo& box = m.tensors[m.boxTensor];
    const TensorInfo& score = m.tensors[m.scoreTensor];
    const uint64_t anchors = m.numAnchors;
    if (anchors == 0 || box.shape.c != 4 || box.shape.elements() != anchors * 4u)
        return fail(e, "box tensor is not [anchors, 1, 4]");
    if (score.shape.c != m.numClasses || score.shape.elements() != anchors * m.numClasses)
        return fail(e, "score tensor is not [anchors, 1, classes]");
    return Status::kOk;
}

}  // namespace

Status loadModel(common::ConstByteSpan blob, Model& m, ErrorText& e) noexcept {
    e.clear();
    const uint8_t* b = blob.data();
    const size_t size = blob.size();
    if (b == nullptr) return fail(e, "no blob");
    if (reinterpret_cast<uintptr_t>(b) % 4u != 0) return fail(e, "blob not 4-byte aligned");
    const Status hs = checkHeader(b, size, e);
    if (hs != Status::kOk) return hs;
    const size_t body = size - format::kCrcBytes;
    m = Model{};
    Tables t;
    if (readCounts(b, body, m, t, e) != Status::kOk) return Status::kInvalid;
    if (readTensors(b, t.tensors, m, e) != Status::kOk) return Status::kInvalid;
    if (readClasses(b, t.classes, m) != Status::kOk) return fail(e, "bad class record");
    m.anchors = reinterpret_cast<const float*>(b + t.anchors);
    if (m.inputTensor >= m.numTensors || m.boxTensor >= m.numTensors ||
        m.scoreTensor >= m.numTensors)
        return fail(e, "input/box/score tensor index out of range");
    const Shape in = m.tensors[m.inputTensor].shape;
    if (rd16(b + 72) != in.h || rd16(b + 74) != in.w || rd16(b + 76) != in.c)
        return fail(e, "header input shape differs from the input tensor");

    bool produced[kMaxTensors] = {};
    produced[m.inputTensor] = true;
    for (size_t i = 0; i < m.numLayers; ++i) {
        detail::LayerOffsets offsets;
        readLayer(b + t.layers + i * format::kLayerRecordBytes, m.layers[i], offsets);
        if (!detail::validateLayer(m, i, offsets, blob.first(body), produced, e))
            return Status::kInvalid;
        m.macs += layerMacs(m, m.layers[i]);
    }
    if (checkHeads(m, produced, e) != Status::kOk) return Status::kInvalid;
    if (m.macs != t.declaredMacs) {
        e.add("declared MACs ").addNumber(t.declaredMacs).add(" differ from the layers' ");
        e.addNumber(m.macs);
        return Status::kInvalid;
    }
    return Status::kOk;
}

}  // namespace vision
