// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <istream>
#include <ostream>
#include <vector>

#include "mavlink_gen/Signing.hpp"

// The three jobs of kestrel-mavlink, on in-memory data and streams so tests can call them directly.
// Each returns the process exit code: 0 ok, 1 when some input was bad (reported on err).
namespace kestrel_mavlink {

// QGroundControl .tlog: each frame preceded by an 8-byte big-endian UNIX timestamp in us.
bool looksLikeTlog(const std::vector<uint8_t>& data);

// One JSON line per frame, then a summary line. tlog: strip the per-frame timestamps first.
int decodeBytes(const std::vector<uint8_t>& data, bool tlog, std::ostream& out, std::ostream& err);

// JSON lines to raw v2 frames; a bad line is reported with its number and skipped.
int encodeLines(std::istream& in, std::ostream& out, std::ostream& err);

// One JSON line per message of the dialect with every field (every array element) set to a
// distinct non-zero value: a template for encode and the input of the end-to-end test.
int sampleLines(std::ostream& out);

struct SignOptions {
    mavlink_gen::SigningKey key;
    uint8_t link_id = 0;
    uint64_t start_timestamp = 0;  // 10 us ticks since 2015-01-01 UTC
};

// Re-frames every known message as a signed v2 frame (an existing signature is replaced). Frames of
// unknown messages cannot be re-checksummed and are passed through unchanged, with a warning.
int signBytes(const std::vector<uint8_t>& data, const SignOptions& options, std::ostream& out, std::ostream& err);

}  // namespace kestrel_mavlink
