// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>

#include "hal/Camera.hpp"
#include "hal/Clock.hpp"

namespace kestrel_main {

// The video-file camera where the build has one (host builds, on OpenCV); nullptr with a
// reason in `error` otherwise. Which file provides it is chosen by the build, not by #if.
hal::Camera* openVideoCamera(hal::Clock& clock, const char* path, char* error, size_t error_len);

}  // namespace kestrel_main
