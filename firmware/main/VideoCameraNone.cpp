// SPDX-License-Identifier: MIT
#include <cstdio>

#include "firmware/main/VideoCamera.hpp"

namespace kestrel_main {

hal::Camera* openVideoCamera(hal::Clock&, const char* path, char* error, size_t error_len) {
    std::snprintf(error, error_len, "this build has no video-file camera (no OpenCV on the target): %s", path);
    return nullptr;
}

}  // namespace kestrel_main
