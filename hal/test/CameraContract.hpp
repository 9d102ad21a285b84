// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>

#include "hal/Camera.hpp"

namespace hal::test {

class CameraRig {
public:
    virtual bool open() = 0;
    virtual Camera& camera() = 0;
    // Makes exactly one new frame available (steps the clock, or has the fake driver capture).
    virtual void produceFrame() = 0;
    // The camera goes away (unplugged, driver gone).
    virtual void disconnect() = 0;
    // Bytes one frame needs in the caller's buffer.
    virtual size_t frameBytes() const = 0;

protected:
    ~CameraRig() = default;
};

void cameraNoNewFrameIsWouldBlock(CameraRig& rig);
void cameraSequenceAndTimeIncrease(CameraRig& rig);
void cameraTooSmallBufferIsInvalidAndKeepsTheFrame(CameraRig& rig);
void cameraFrameDescriptionFitsTheBuffer(CameraRig& rig);
void cameraDisconnectedIsNotOpen(CameraRig& rig);

}  // namespace hal::test

#define KESTREL_CAMERA_CONTRACT(group)                                                                  \
    TEST(group, NoNewFrameIsWouldBlock) { hal::test::cameraNoNewFrameIsWouldBlock(rig); }               \
    TEST(group, SequenceAndTimeIncrease) { hal::test::cameraSequenceAndTimeIncrease(rig); }             \
    TEST(group, TooSmallBufferIsInvalidAndKeepsTheFrame) {                                              \
        hal::test::cameraTooSmallBufferIsInvalidAndKeepsTheFrame(rig);                                  \
    }                                                                                                   \
    TEST(group, FrameDescriptionFitsTheBuffer) { hal::test::cameraFrameDescriptionFitsTheBuffer(rig); } \
    TEST(group, DisconnectedIsNotOpen) { hal::test::cameraDisconnectedIsNotOpen(rig); }
