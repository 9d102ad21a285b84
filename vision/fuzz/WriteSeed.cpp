// SPDX-License-Identifier: MIT
// Writes the fuzzer's seed corpus: a small valid SSD blob (the one the loader tests use).
#include <cstdio>

#include "vision/test/BlobBuilder.hpp"

int main(int argc, char** argv) {
    if (argc != 2) return 2;
    const std::vector<uint8_t> blob = vision::test::BlobBuilder::smallSsd(3).build();
    FILE* f = std::fopen(argv[1], "wb");
    if (f == nullptr) return 1;
    const bool ok = std::fwrite(blob.data(), 1, blob.size(), f) == blob.size();
    return std::fclose(f) == 0 && ok ? 0 : 1;
}
