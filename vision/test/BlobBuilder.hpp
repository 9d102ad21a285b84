// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string>
#include <vector>

// Test-side writer of model blobs (the layout of vision/ModelFormat.hpp), so tests can build
// small models, break them on purpose, and feed the loader and the engine.
namespace vision::test {

struct LayerSpec {
    uint8_t op = 1, kernel = 1, stride = 1, axis = 0;
    int8_t actMin = -128, actMax = 127;
    std::vector<uint16_t> inputs;
    uint16_t output = 0;
    std::vector<int8_t> weights;
    std::vector<int32_t> bias;
    std::vector<int32_t> quant;
};

struct TensorSpec {
    uint16_t h, w, c;
    float scale;
    int32_t zeroPoint;
};

class BlobBuilder {
public:
    uint16_t tensor(uint16_t h, uint16_t w, uint16_t c, float scale = 0.05f, int32_t zp = 0);
    // Random weights/bias/multipliers of a plausible size, from the builder's own seed.
    void conv(uint16_t in, uint16_t out, uint8_t kernel, uint8_t stride, bool relu6 = false);
    void depthwise(uint16_t in, uint16_t out, uint8_t kernel, uint8_t stride, bool relu6 = false);
    void add(uint16_t a, uint16_t b, uint16_t out);
    void concat(const std::vector<uint16_t>& inputs, uint16_t out, uint8_t axis);
    void reshape(uint16_t in, uint16_t out);
    void upsample(uint16_t in, uint16_t out);
    // input h x w x 4 -> upsample2x -> out_h x out_w x 4, reshaped into the box tensor; a 1x1
    // conv of the upsampled map gives the scores.
    static BlobBuilder upsampling(uint16_t h, uint16_t w, uint16_t out_h, uint16_t out_w);
    void layer(const LayerSpec& spec) { m_layers.push_back(spec); }
    void io(uint16_t input, uint16_t box, uint16_t score, uint16_t classes);

    std::vector<LayerSpec>& layers() { return m_layers; }
    std::vector<TensorSpec>& tensors() { return m_tensors; }
    uint16_t& version() { return m_version; }
    uint64_t macs() const;
    std::vector<uint8_t> build() const;

    // A small complete SSD: 12x16x3 input, conv s2, depthwise, residual add, two heads of one
    // anchor per cell reshaped and concatenated over two feature maps; 2 classes.
    static BlobBuilder smallSsd(uint32_t seed = 1);

private:
    uint32_t next();

    std::vector<TensorSpec> m_tensors;
    std::vector<LayerSpec> m_layers;
    uint16_t m_input = 0, m_box = 0, m_score = 0, m_classes = 2;
    uint16_t m_version = 1;
    uint32_t m_state = 12345;
};

// Re-stamps total size and CRC after a test edited bytes, so only the intended fault remains.
void refreshCrc(std::vector<uint8_t>& blob);
void put16(std::vector<uint8_t>& b, size_t at, uint16_t v);
void put32(std::vector<uint8_t>& b, size_t at, uint32_t v);

}  // namespace vision::test
