// SPDX-License-Identifier: MIT
#include "hal/test/CameraContract.hpp"

#include <vector>

#include "common/Status.hpp"

#include "CppUTest/TestHarness.h"

namespace hal::test {

using common::Status;

namespace {
struct Buffer {
    explicit Buffer(size_t bytes) : storage(bytes + 16, 0xEE) {
        fb.data = storage.data();
        fb.capacity = bytes;
    }
    std::vector<uint8_t> storage;
    FrameBuffer fb;
};
}  // namespace

void cameraNoNewFrameIsWouldBlock(CameraRig& rig) {
    // GIVEN a frame that has been handed out WHEN asked again before the next one
    CHECK(rig.open());
    Buffer b(rig.frameBytes());
    rig.produceFrame();
    CHECK(rig.camera().latest(b.fb) == Status::kOk);
    // THEN kWouldBlock, every time, until a new frame exists
    CHECK(rig.camera().latest(b.fb) == Status::kWouldBlock);
    CHECK(rig.camera().latest(b.fb) == Status::kWouldBlock);
    rig.produceFrame();
    CHECK(rig.camera().latest(b.fb) == Status::kOk);
}

void cameraSequenceAndTimeIncrease(CameraRig& rig) {
    CHECK(rig.open());
    Buffer b(rig.frameBytes());
    rig.produceFrame();
    CHECK(rig.camera().latest(b.fb) == Status::kOk);
    uint32_t last_seq = b.fb.sequence;
    uint64_t last_us = b.fb.timestamp_us;
    for (int i = 0; i < 10; ++i) {
        rig.produceFrame();
        CHECK(rig.camera().latest(b.fb) == Status::kOk);
        CHECK(b.fb.sequence > last_seq);
        CHECK(b.fb.timestamp_us > last_us);
        last_seq = b.fb.sequence;
        last_us = b.fb.timestamp_us;
    }
}

void cameraTooSmallBufferIsInvalidAndKeepsTheFrame(CameraRig& rig) {
    // GIVEN a new frame WHEN the caller offers one byte too few, or no memory at all
    CHECK(rig.open());
    rig.produceFrame();
    Buffer small(rig.frameBytes() - 1);
    CHECK(rig.camera().latest(small.fb) == Status::kInvalid);
    CHECK(small.storage[0] == 0xEE);  // nothing was written into it
    FrameBuffer none;
    none.capacity = rig.frameBytes();
    CHECK(rig.camera().latest(none) == Status::kInvalid);
    // THEN the frame is still there for a proper buffer
    Buffer b(rig.frameBytes());
    CHECK(rig.camera().latest(b.fb) == Status::kOk);
}

void cameraFrameDescriptionFitsTheBuffer(CameraRig& rig) {
    CHECK(rig.open());
    Buffer b(rig.frameBytes());
    rig.produceFrame();
    CHECK(rig.camera().latest(b.fb) == Status::kOk);
    CHECK(b.fb.width_px > 0);
    CHECK(b.fb.height_px > 0);
    CHECK(b.fb.stride_bytes >= b.fb.width_px * bytesPerPixel(b.fb.format));
    CHECK(b.fb.bytes() <= b.fb.capacity);
    CHECK(b.storage[b.fb.capacity] == 0xEE);  // nothing past capacity was touched
}

void cameraDisconnectedIsNotOpen(CameraRig& rig) {
    // GIVEN a working camera WHEN it goes away, even with a frame pending
    CHECK(rig.open());
    Buffer b(rig.frameBytes());
    rig.produceFrame();
    CHECK(rig.camera().latest(b.fb) == Status::kOk);
    rig.disconnect();
    rig.produceFrame();
    // THEN kNotOpen, and it stays so
    CHECK(rig.camera().latest(b.fb) == Status::kNotOpen);
    CHECK(rig.camera().latest(b.fb) == Status::kNotOpen);
}

}  // namespace hal::test
