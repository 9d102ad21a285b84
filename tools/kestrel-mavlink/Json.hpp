// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <utility>
#include <vector>

// A small JSON reader for one line of input at a time. Numbers keep their source text so 64-bit
// integers and floats can be converted exactly by whoever knows the target type.
namespace kestrel_mavlink {

struct JsonValue {
    enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
    Kind kind = Kind::kNull;
    bool boolean = false;
    std::string text;  // a number's source text, or a string's decoded bytes
    std::vector<JsonValue> items;
    std::vector<std::pair<std::string, JsonValue>> members;

    const JsonValue* find(const std::string& key) const;
};

// Parses one complete JSON value (surrounding whitespace allowed). On failure returns false and
// sets error to a message naming the column (1-based).
bool parseJson(const std::string& text, JsonValue& out, std::string& error);

// Appends s as a JSON string literal; bytes outside printable ASCII become \u00XX, so any byte
// string survives a round trip through parseJson.
void appendJsonString(std::string& out, const std::string& s);

}  // namespace kestrel_mavlink
