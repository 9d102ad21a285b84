// SPDX-License-Identifier: MIT
#include "vision/ModelLoader.hpp"

#include <cstring>
#include <vector>

#include "CppUTest/TestHarness.h"
#include "vision/test/BlobBuilder.hpp"

namespace common {
SimpleString StringFrom(Status s) { return SimpleString(statusName(s)); }
}  // namespace common

using common::Status;
using vision::ErrorText;
using vision::Model;
using vision::test::BlobBuilder;
using vision::test::put16;
using vision::test::put32;
using vision::test::refreshCrc;

namespace {
Model g_model;  // large; static like in the firmware

Status load(const std::vector<uint8_t>& blob, ErrorText& e) {
    return vision::loadModel(common::ConstByteSpan(blob.data(), blob.size()), g_model, e);
}
bool mentions(const ErrorText& e, const char* what) { return std::strstr(e.text(), what) != nullptr; }

size_t layerRecord(const std::vector<uint8_t>& b, size_t layer) {
    const size_t off = b[32] | (b[33] << 8) | (b[34] << 16) | (size_t(b[35]) << 24);
    return off + 52 * layer;
}
}  // namespace

TEST_GROUP(ModelLoader){};

TEST(ModelLoader, LoadsAValidBlob) {
    // GIVEN a small well-formed SSD
    BlobBuilder builder = BlobBuilder::smallSsd();
    const std::vector<uint8_t> blob = builder.build();
    ErrorText e;
    // WHEN loaded THEN every header field and the MAC count are as built
    CHECK_EQUAL(Status::kOk, load(blob, e));
    STRCMP_EQUAL("", e.text());
    LONGS_EQUAL(builder.tensors().size(), g_model.numTensors);
    LONGS_EQUAL(builder.layers().size(), g_model.numLayers);
    LONGS_EQUAL(60, g_model.numAnchors);
    LONGS_EQUAL(2, g_model.numClasses);
    STRCMP_EQUAL("class1", g_model.classes[1].name);
    DOUBLES_EQUAL(0.3, g_model.classes[1].width_m, 1e-6);
    UNSIGNED_LONGS_EQUAL(builder.macs(), g_model.macs);
    DOUBLES_EQUAL(0.2, g_model.variance[2], 1e-6);
    LONGS_EQUAL(12, g_model.tensors[g_model.inputTensor].shape.h);
}

TEST(ModelLoader, EveryTruncationIsRefusedCleanly) {
    const std::vector<uint8_t> blob = BlobBuilder::smallSsd().build();
    for (size_t n = 0; n < blob.size(); n += 1) {
        std::vector<uint8_t> cut(blob.begin(), blob.begin() + static_cast<long>(n));
        ErrorText e;
        CHECK(load(cut, e) != Status::kOk);
        CHECK(!e.empty());
    }
}

TEST(ModelLoader, CorruptedByteFailsTheCrc) {
    std::vector<uint8_t> blob = BlobBuilder::smallSsd().build();
    blob[blob.size() / 2] ^= 0x40;
    ErrorText e;
    CHECK_EQUAL(Status::kInvalid, load(blob, e));
    CHECK(mentions(e, "CRC"));
}

TEST(ModelLoader, UnknownVersionIsUnsupported) {
    BlobBuilder b = BlobBuilder::smallSsd();
    b.version() = 2;
    ErrorText e;
    CHECK_EQUAL(Status::kUnsupported, load(b.build(), e));
    CHECK(mentions(e, "version 2"));
}

TEST(ModelLoader, BadMagicIsRefused) {
    std::vector<uint8_t> blob = BlobBuilder::smallSsd().build();
    blob[0] = 'X';
    refreshCrc(blob);
    ErrorText e;
    CHECK_EQUAL(Status::kInvalid, load(blob, e));
    CHECK(mentions(e, "magic"));
}

TEST(ModelLoader, ShapesThatDoNotChainAreRefused) {
    // GIVEN the first conv's output claims 7 rows where stride 2 on 12 rows gives 6
    BlobBuilder b = BlobBuilder::smallSsd();
    b.tensors()[1].h = 7;
    ErrorText e;
    CHECK_EQUAL(Status::kInvalid, load(b.build(), e));
    CHECK(mentions(e, "layer 0"));
}

TEST(ModelLoader, UseBeforeDefinitionIsRefused) {
    BlobBuilder b = BlobBuilder::smallSsd();
    b.layers()[1].inputs[0] = 3;  // depthwise reads t3, computed by layer 2
    ErrorText e;
    CHECK_EQUAL(Status::kInvalid, load(b.build(), e));
    CHECK(mentions(e, "not computed"));
}

TEST(ModelLoader, WeightsOutsideTheBlobAreRefused) {
    std::vector<uint8_t> blob = BlobBuilder::smallSsd().build();
    put32(blob, layerRecord(blob, 0) + 28, static_cast<uint32_t>(blob.size() - 8));
    refreshCrc(blob);
    ErrorText e;
    CHECK_EQUAL(Status::kInvalid, load(blob, e));
    CHECK(mentions(e, "outside the blob"));
}

TEST(ModelLoader, UnknownOperatorIsRefused) {
    std::vector<uint8_t> blob = BlobBuilder::smallSsd().build();
    blob[layerRecord(blob, 3)] = 99;
    refreshCrc(blob);
    ErrorText e;
    CHECK_EQUAL(Status::kInvalid, load(blob, e));
    CHECK(mentions(e, "layer 3: unknown operator"));
}

TEST(ModelLoader, OutOfRangeShiftIsRefused) {
    BlobBuilder b = BlobBuilder::smallSsd();
    b.layers()[0].quant[b.tensors()[1].c] = 40;  // first channel's shift
    ErrorText e;
    CHECK_EQUAL(Status::kInvalid, load(b.build(), e));
    CHECK(mentions(e, "shift"));
}

TEST(ModelLoader, TensorCountBeyondCapacityIsRefused) {
    std::vector<uint8_t> blob = BlobBuilder::smallSsd().build();
    put16(blob, 12, 300);
    refreshCrc(blob);
    ErrorText e;
    CHECK_EQUAL(Status::kInvalid, load(blob, e));
    CHECK(mentions(e, "out of range"));
}

TEST(ModelLoader, AnchorsMustMatchTheBoxTensor) {
    std::vector<uint8_t> blob = BlobBuilder::smallSsd().build();
    put32(blob, 24, 59);
    refreshCrc(blob);
    ErrorText e;
    CHECK_EQUAL(Status::kInvalid, load(blob, e));
    CHECK(mentions(e, "box tensor"));
}

TEST(ModelLoader, ConcatThatDoesNotAddUpIsRefused) {
    BlobBuilder b = BlobBuilder::smallSsd();
    b.tensors()[5].c = 15;  // concat of 8 + 8 channels
    ErrorText e;
    CHECK_EQUAL(Status::kInvalid, load(b.build(), e));
    CHECK(mentions(e, "layer 4"));
}

TEST(ModelLoader, TensorsOver16MiElementsAreRefused) {
    // GIVEN a data-movement tensor (no MACs to give it away) of 65535 x 65535 x 8 elements,
    // whose byte count would wrap 32-bit arithmetic
    BlobBuilder b = BlobBuilder::smallSsd();
    b.tensors()[5].h = 65535;
    b.tensors()[5].w = 65535;
    ErrorText e;
    CHECK_EQUAL(Status::kInvalid, load(b.build(), e));
    CHECK(mentions(e, "tensor 5"));
}

TEST(ModelLoader, UpsampleMustDoubleAndKeepTheQuantisation) {
    ErrorText e;
    CHECK_EQUAL(Status::kOk, load(BlobBuilder::upsampling(3, 4, 6, 8).build(), e));
    CHECK_EQUAL(Status::kOk, load(BlobBuilder::upsampling(3, 4, 5, 7).build(), e));
    // Three times the rows; one row more than twice; two fewer.
    for (const uint16_t rows : {uint16_t{9}, uint16_t{7}, uint16_t{4}}) {
        ErrorText bad;
        CHECK_EQUAL(Status::kInvalid, load(BlobBuilder::upsampling(3, 4, rows, 8).build(), bad));
        CHECK(mentions(bad, "layer 0: upsample output is not twice"));
    }
    BlobBuilder channels = BlobBuilder::upsampling(3, 4, 6, 8);
    channels.tensors()[0].c = 3;
    ErrorText ec;
    CHECK_EQUAL(Status::kInvalid, load(channels.build(), ec));
    CHECK(mentions(ec, "upsample output is not twice"));
    BlobBuilder requant = BlobBuilder::upsampling(3, 4, 6, 8);
    requant.tensors()[1].scale = 0.06f;
    ErrorText eq;
    CHECK_EQUAL(Status::kInvalid, load(requant.build(), eq));
    CHECK(mentions(eq, "upsample changes the quantisation"));
    BlobBuilder data = BlobBuilder::upsampling(3, 4, 6, 8);
    data.layers()[0].quant = {1};
    ErrorText ed;
    CHECK_EQUAL(Status::kInvalid, load(data.build(), ed));
    CHECK(mentions(ed, "upsample carries no data"));
}
