// SPDX-License-Identifier: MIT
#include "tools/kestrel-detect/Inputs.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace kdetect {

namespace {
std::string extensionOf(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

bool isImagePath(const std::string& path) {
    static const char* const kImages[] = {".png", ".jpg", ".jpeg", ".bmp", ".ppm", ".pgm", ".tif", ".tiff", ".webp"};
    const std::string ext = extensionOf(path);
    return std::any_of(std::begin(kImages), std::end(kImages), [&](const char* e) { return ext == e; });
}
}  // namespace

bool isVideoPath(const std::string& path) {
    static const char* const kVideos[] = {".avi", ".mp4", ".mkv", ".mov", ".webm", ".m4v", ".mpg", ".mpeg", ".h264"};
    const std::string ext = extensionOf(path);
    return std::any_of(std::begin(kVideos), std::end(kVideos), [&](const char* e) { return ext == e; });
}

std::vector<Item> expandInputs(const std::vector<std::string>& paths) {
    std::vector<Item> items;
    for (const std::string& p : paths) {
        std::error_code ec;
        if (!std::filesystem::is_directory(p, ec)) {
            items.push_back({p, isVideoPath(p)});
            continue;
        }
        std::vector<std::string> files;
        for (const auto& entry : std::filesystem::directory_iterator(p, ec)) {
            const std::string f = entry.path().string();
            if (entry.is_regular_file(ec) && (isImagePath(f) || isVideoPath(f))) files.push_back(f);
        }
        std::sort(files.begin(), files.end());
        for (const std::string& f : files) items.push_back({f, isVideoPath(f)});
    }
    return items;
}

}  // namespace kdetect
