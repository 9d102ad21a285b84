// SPDX-License-Identifier: MIT
#include "vision/Preprocess.hpp"

#include <vector>

#include "CppUTest/TestHarness.h"

using namespace vision;

namespace {
// Quantisation that maps pixel v to v - 128 exactly: mean 0, std 1, scale 1, zero point -128.
TensorInfo input(uint16_t h, uint16_t w) {
    TensorInfo t;
    t.shape = Shape{h, w, 3};
    t.scale = 1.0f;
    t.zeroPoint = -128;
    return t;
}
ImageView view(const std::vector<uint8_t>& px, uint32_t w, uint32_t h, PixelLayout l, uint32_t bpp) {
    return ImageView{px.data(), w, h, w * bpp, l};
}
}  // namespace

TEST_GROUP(Preprocess) {
    Preprocess pre;
};

TEST(Preprocess, SameSizeRgbIsCopiedThroughTheQuantiser) {
    // GIVEN a 4x3 RGB frame and a 4x3 model input
    std::vector<uint8_t> px(4 * 3 * 3);
    for (size_t i = 0; i < px.size(); ++i) px[i] = static_cast<uint8_t>(i * 7);
    CHECK(pre.init(input(3, 4), 0.0f, 1.0f) == common::Status::kOk);
    std::vector<int8_t> out(px.size());
    CHECK(pre.run(view(px, 4, 3, PixelLayout::kRgb24, 3), Roi{}, {out.data(), out.size()}) ==
          common::Status::kOk);
    // THEN every value is the pixel minus 128
    for (size_t i = 0; i < px.size(); ++i) LONGS_EQUAL(px[i] - 128, out[i]);
}

TEST(Preprocess, HalvingAveragesNeighbours) {
    // GIVEN a grey 640x480 ramp across x, resized to 320x240
    std::vector<uint8_t> px(640 * 480);
    for (uint32_t y = 0; y < 480; ++y)
        for (uint32_t x = 0; x < 640; ++x) px[y * 640 + x] = static_cast<uint8_t>((x * 3) % 200);
    CHECK(pre.init(input(240, 320), 0.0f, 1.0f) == common::Status::kOk);
    std::vector<int8_t> out(240 * 320 * 3);
    CHECK(pre.run(view(px, 640, 480, PixelLayout::kGray8, 1), Roi{}, {out.data(), out.size()}) ==
          common::Status::kOk);
    // THEN output x is the rounded mean of source 2x and 2x + 1
    for (uint32_t x = 0; x < 320; x += 13) {
        const int32_t a = px[2 * x], b = px[2 * x + 1];
        LONGS_EQUAL((a + b + 1) / 2 - 128, out[(100 * 320 + x) * 3 + 1]);
    }
}

TEST(Preprocess, YuyvWhiteBlackAndRed) {
    // GIVEN YUYV pixels: white (235,128,128), black (16), pure red (81, 90, 240)
    const std::vector<uint8_t> px = {235, 128, 235, 128, 16, 128, 16, 128, 81, 90, 81, 240};
    TensorInfo t = input(1, 6);
    CHECK(pre.init(t, 0.0f, 1.0f) == common::Status::kOk);
    std::vector<int8_t> out(18);
    CHECK(pre.run(view(px, 6, 1, PixelLayout::kYuyv, 2), Roi{}, {out.data(), out.size()}) ==
          common::Status::kOk);
    LONGS_EQUAL(127, out[0]);    // R 255
    LONGS_EQUAL(127, out[2]);    // B 255
    LONGS_EQUAL(-128, out[7]);   // black G 0
    CHECK(out[12] > 100);        // red: R high
    CHECK(out[13] < -100);       //      G low
    CHECK(out[14] < -100);       //      B low
}

TEST(Preprocess, RegionOfInterestCropsAndMapsBack) {
    // GIVEN an 8x8 grey frame whose value encodes position, ROI = the 4x4 lower right quarter
    std::vector<uint8_t> px(64);
    for (uint32_t i = 0; i < 64; ++i) px[i] = static_cast<uint8_t>(i);
    CHECK(pre.init(input(4, 4), 0.0f, 1.0f) == common::Status::kOk);
    std::vector<int8_t> out(48);
    CHECK(pre.run(view(px, 8, 8, PixelLayout::kGray8, 1), Roi{4, 4, 4, 4},
                  {out.data(), out.size()}) == common::Status::kOk);
    LONGS_EQUAL(36 - 128, out[0]);                 // (4, 4)
    LONGS_EQUAL(63 - 128, out[(3 * 4 + 3) * 3]);   // (7, 7)
    // AND a box over the whole model input maps back onto the ROI
    const PixelBox b = pre.toFrame(Box{0.0f, 0.0f, 1.0f, 0.5f});
    DOUBLES_EQUAL(4.0, b.xmin_px, 1e-6);
    DOUBLES_EQUAL(8.0, b.xmax_px, 1e-6);
    DOUBLES_EQUAL(6.0, b.ymax_px, 1e-6);
}

TEST(Preprocess, RefusesRoisOutsideTheFrameAndWrongBuffers) {
    std::vector<uint8_t> px(64);
    CHECK(pre.init(input(4, 4), 0.0f, 1.0f) == common::Status::kOk);
    std::vector<int8_t> out(48);
    const ImageView v = view(px, 8, 8, PixelLayout::kGray8, 1);
    CHECK(pre.run(v, Roi{6, 0, 4, 4}, {out.data(), out.size()}) == common::Status::kInvalid);
    CHECK(pre.run(v, Roi{}, {out.data(), 47}) == common::Status::kInvalid);
    CHECK(pre.run(ImageView{px.data(), 8, 8, 4, PixelLayout::kGray8}, Roi{},
                  {out.data(), out.size()}) == common::Status::kInvalid);
}

TEST(Preprocess, QuantisesWithTheModelNormalisation) {
    // GIVEN mean 127.5, std 127.5 (pixels to [-1, 1]) and input scale 1/128, zero point 0
    TensorInfo t = input(1, 1);
    t.scale = 1.0f / 128.0f;
    t.zeroPoint = 0;
    CHECK(pre.init(t, 127.5f, 127.5f) == common::Status::kOk);
    const std::vector<uint8_t> px = {0, 255, 128};
    std::vector<int8_t> out(3);
    CHECK(pre.run(view(px, 1, 1, PixelLayout::kRgb24, 3), Roi{}, {out.data(), 3}) ==
          common::Status::kOk);
    LONGS_EQUAL(-128, out[0]);
    LONGS_EQUAL(127, out[1]);  // +1.0 -> 128, saturated
    LONGS_EQUAL(1, out[2]);    // 0.5/127.5*128 = 0.50 -> 1 (round half away)
}
