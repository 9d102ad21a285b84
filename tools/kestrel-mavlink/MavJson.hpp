// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "mavlink_gen/Frame.hpp"
#include "mavlink_gen/Parser.hpp"
#include "tools/kestrel-mavlink/Json.hpp"

// MAVLink frames <-> JSON lines, driven by the generated field metadata (no per-message code).
// Conventions: fields under their XML names; non-finite floats as "NaN", "Infinity", "-Infinity";
// 64-bit integers as numbers up to 2^53 and as strings beyond; char[] as strings; other arrays as
// JSON arrays; floats printed with %.9g and doubles with %.17g so they read back exactly.
namespace kestrel_mavlink {

// {"seq","sysid","compid","msgid","name","crc_ok","signed","fields":{...}} for one frame; signed
// frames add "link_id" and "sign_ts", unknown ones add "payload" (hex).
std::string frameToJson(const mavlink_gen::FrameView& frame);

// {"summary":{...}} with every parser counter.
std::string statsToJson(const mavlink_gen::ParserStats& stats);

struct EncodedLine {
    bool skipped = false;  // blank line or a decode summary line: nothing to write
    std::vector<uint8_t> frame;
};

// One JSON line (the frameToJson form; fields left out encode as 0) to one unsigned v2 frame.
// False with error set (without a line number; the caller adds it) on bad input.
bool jsonToFrame(const std::string& line, EncodedLine& out, std::string& error);

}  // namespace kestrel_mavlink
