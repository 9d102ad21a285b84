// SPDX-License-Identifier: MIT
#pragma once
#include "common/Status.hpp"
#include "hal/Frame.hpp"

namespace hal {

// Latest-value camera. latest() never blocks: it copies the newest frame not yet handed out
// into the caller's buffer (kOk), returns kWouldBlock when no newer frame exists, kInvalid when
// the buffer is too small, kNotOpen/kIoError when the device is gone. Backends keep frames in a
// fixed ring filled by their capture path.
class Camera {
public:
    [[nodiscard]] virtual common::Status latest(FrameBuffer& dst) noexcept = 0;

protected:
    ~Camera() = default;
};

}  // namespace hal
