// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>

namespace kdetect {

struct Item {
    std::string path;
    bool video = false;
};

// Command-line paths to work items: a folder gives its image and video files (sorted, not
// recursive); a file is a video when its extension says so, else an image. Paths that do not
// exist stay in the list, so the run reports them in order and goes on.
std::vector<Item> expandInputs(const std::vector<std::string>& paths);

bool isVideoPath(const std::string& path);

}  // namespace kdetect
