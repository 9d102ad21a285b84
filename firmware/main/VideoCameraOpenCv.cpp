// SPDX-License-Identifier: MIT
#include <cstdio>

#include "firmware/main/VideoCamera.hpp"
#include "hal/opencv/VideoFileCamera.hpp"

namespace kestrel_main {

hal::Camera* openVideoCamera(hal::Clock& clock, const char* path, char* error, size_t error_len) {
    static hal::opencv::VideoFileCamera camera(clock);
    if (camera.open(path) == common::Status::kOk) return &camera;
    std::snprintf(error, error_len, "%s", camera.lastError());
    return nullptr;
}

}  // namespace kestrel_main
