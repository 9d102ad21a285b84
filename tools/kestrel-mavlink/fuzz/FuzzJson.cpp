// SPDX-License-Identifier: MIT
// libFuzzer target for the tool's text side: any line through jsonToFrame, and any bytes through
// decode (JSON out) and back through encode. Bad input must give an error, never a crash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "tools/kestrel-mavlink/MavJson.hpp"
#include "tools/kestrel-mavlink/Streams.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    kestrel_mavlink::EncodedLine line;
    std::string error;
    if (!kestrel_mavlink::jsonToFrame(text, line, error) && error.empty()) std::abort();

    // Bytes -> JSON -> bytes: whatever decode prints, encode must accept every frame line.
    std::ostringstream json, err;
    kestrel_mavlink::decodeBytes(std::vector<uint8_t>(data, data + size), false, json, err);
    std::istringstream in(json.str());
    std::ostringstream frames, encodeErr;
    kestrel_mavlink::encodeLines(in, frames, encodeErr);
    if (encodeErr.str().find("unknown msgid") == std::string::npos && !encodeErr.str().empty()) std::abort();
    return 0;
}
