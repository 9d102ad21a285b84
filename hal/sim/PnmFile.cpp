// SPDX-License-Identifier: MIT
#include "hal/sim/PnmFile.hpp"

#include <cstdio>

namespace hal::sim {

using common::Status;

namespace {

constexpr uint32_t kMaxDimension_px = 8192;

// Skips whitespace and '#' comments, then reads one decimal header field.
bool readField(std::FILE* f, uint32_t& value) noexcept {
    int c = std::fgetc(f);
    for (int guard = 0; guard < 4096; ++guard) {
        if (c == '#') {
            while (c != '\n' && c != EOF) c = std::fgetc(f);
        } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
            c = std::fgetc(f);
        } else {
            break;
        }
    }
    if (c < '0' || c > '9') return false;
    uint64_t v = 0;
    while (c >= '0' && c <= '9' && v <= kMaxDimension_px * 4ull) {
        v = v * 10 + static_cast<uint64_t>(c - '0');
        c = std::fgetc(f);
    }
    // One whitespace byte ends the field; after maxval it is the last header byte.
    if (c != ' ' && c != '\t' && c != '\n' && c != '\r') return false;
    value = static_cast<uint32_t>(v);
    return true;
}

Status readOpen(std::FILE* f, common::ByteSpan storage, Image& out) noexcept {
    const int p = std::fgetc(f);
    const int kind = std::fgetc(f);
    if (p != 'P' || (kind != '5' && kind != '6')) return Status::kInvalid;
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t maxval = 0;
    if (!readField(f, width) || !readField(f, height) || !readField(f, maxval)) return Status::kInvalid;
    if (width == 0 || height == 0 || width > kMaxDimension_px || height > kMaxDimension_px) return Status::kInvalid;
    if (maxval == 0 || maxval > 255) return Status::kInvalid;  // 16-bit samples are not supported
    const PixelFormat format = kind == '5' ? PixelFormat::kGray8 : PixelFormat::kRgb24;
    const uint32_t stride = width * bytesPerPixel(format);
    const size_t bytes = static_cast<size_t>(stride) * height;
    if (storage.size() < bytes) return Status::kFull;
    if (std::fread(storage.data(), 1, bytes, f) != bytes) return Status::kInvalid;
    out.data = storage.data();
    out.width_px = width;
    out.height_px = height;
    out.stride_bytes = stride;
    out.format = format;
    return Status::kOk;
}

}  // namespace

Status readPnm(const char* path, common::ByteSpan storage, Image& out) noexcept {
    std::FILE* f = path != nullptr ? std::fopen(path, "rb") : nullptr;
    if (f == nullptr) return Status::kNotOpen;
    const Status s = readOpen(f, storage, out);
    std::fclose(f);
    return s;
}

}  // namespace hal::sim
