// SPDX-License-Identifier: MIT
#include "tools/kestrel-mavlink/MavJson.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "mavlink/MessageTable.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/Wire.hpp"

namespace kestrel_mavlink {

using mavlink_gen::FieldInfo;
using mavlink_gen::FieldType;
using mavlink_gen::MessageInfo;
namespace wire = mavlink_gen::wire;

namespace {

constexpr uint64_t kJsonExactInt = uint64_t{1} << 53;  // larger integers go out as strings

template <typename T>
T read(const uint8_t* p) {
    T v{};
    wire::get(p, v);
    return v;
}

void appendFloat(std::string& out, double v, bool single) {
    if (std::isnan(v)) {
        out += "\"NaN\"";
    } else if (std::isinf(v)) {
        out += v > 0 ? "\"Infinity\"" : "\"-Infinity\"";
    } else {
        char buf[40];
        std::snprintf(buf, sizeof(buf), single ? "%.9g" : "%.17g", v);
        out += buf;
    }
}

void appendElement(std::string& out, FieldType t, const uint8_t* p) {
    switch (t) {
        case FieldType::kUint8: out += std::to_string(read<uint8_t>(p)); break;
        case FieldType::kInt8: out += std::to_string(read<int8_t>(p)); break;
        case FieldType::kChar: out += std::to_string(static_cast<unsigned>(p[0])); break;
        case FieldType::kUint16: out += std::to_string(read<uint16_t>(p)); break;
        case FieldType::kInt16: out += std::to_string(read<int16_t>(p)); break;
        case FieldType::kUint32: out += std::to_string(read<uint32_t>(p)); break;
        case FieldType::kInt32: out += std::to_string(read<int32_t>(p)); break;
        case FieldType::kFloat: appendFloat(out, static_cast<double>(read<float>(p)), true); break;
        case FieldType::kDouble: appendFloat(out, read<double>(p), false); break;
        case FieldType::kUint64: {
            const uint64_t v = read<uint64_t>(p);
            out += v > kJsonExactInt ? "\"" + std::to_string(v) + "\"" : std::to_string(v);
            break;
        }
        case FieldType::kInt64: {
            const int64_t v = read<int64_t>(p);
            const uint64_t mag = v < 0 ? 0u - static_cast<uint64_t>(v) : static_cast<uint64_t>(v);
            out += mag > kJsonExactInt ? "\"" + std::to_string(v) + "\"" : std::to_string(v);
            break;
        }
    }
}

void appendField(std::string& out, const FieldInfo& f, const uint8_t* payload) {
    const uint8_t* p = payload + f.offset;
    const size_t size = mavlink_gen::fieldTypeSize(f.type);
    if (f.array_len == 0) {
        appendElement(out, f.type, p);
    } else if (f.type == FieldType::kChar) {
        size_t n = 0;
        while (n < f.array_len && p[n] != 0) ++n;  // NUL-padded, or full without NUL
        appendJsonString(out, std::string(reinterpret_cast<const char*>(p), n));
    } else {
        out.push_back('[');
        for (size_t i = 0; i < f.array_len; ++i) {
            if (i != 0) out.push_back(',');
            appendElement(out, f.type, p + i * size);
        }
        out.push_back(']');
    }
}

std::string hex(common::ConstByteSpan bytes) {
    static const char kDigits[] = "0123456789abcdef";
    std::string s;
    for (uint8_t b : bytes) {
        s.push_back(kDigits[b >> 4]);
        s.push_back(kDigits[b & 0xF]);
    }
    return s;
}

void appendKeyNumber(std::string& out, const char* key, uint64_t v) {
    out += '"';
    out += key;
    out += "\":";
    out += std::to_string(v);
}

// ---- JSON -> payload ----

bool isIntegerText(const std::string& t) {
    if (t.empty()) return false;
    size_t i = t[0] == '-' ? 1u : 0u;
    if (i == t.size()) return false;
    for (; i < t.size(); ++i) {
        if (t[i] < '0' || t[i] > '9') return false;
    }
    return true;
}

// Integer fields take JSON integers, or strings of digits (how 64-bit values beyond 2^53 travel).
bool integerOf(const JsonValue& v, bool is_signed, int64_t lo, uint64_t hi, uint64_t& bits, std::string& error) {
    if (v.kind != JsonValue::Kind::kNumber && v.kind != JsonValue::Kind::kString) {
        error = "expected an integer";
        return false;
    }
    if (!isIntegerText(v.text)) {
        error = "expected an integer, got " + (v.kind == JsonValue::Kind::kString ? "\"" + v.text + "\"" : v.text);
        return false;
    }
    errno = 0;
    if (v.text[0] == '-') {
        const long long s = std::strtoll(v.text.c_str(), nullptr, 10);
        if (errno == ERANGE || !is_signed || s < lo) {
            error = "value " + v.text + " out of range";
            return false;
        }
        bits = static_cast<uint64_t>(s);
        return true;
    }
    const unsigned long long u = std::strtoull(v.text.c_str(), nullptr, 10);
    if (errno == ERANGE || u > hi) {
        error = "value " + v.text + " out of range";
        return false;
    }
    bits = static_cast<uint64_t>(u);
    return true;
}

bool floatOf(const JsonValue& v, bool single, double& d, float& f, std::string& error) {
    if (v.kind == JsonValue::Kind::kString) {
        if (v.text == "NaN") {
            d = std::nan("");
        } else if (v.text == "Infinity") {
            d = HUGE_VAL;
        } else if (v.text == "-Infinity") {
            d = -HUGE_VAL;
        } else {
            error = "expected a number or \"NaN\"/\"Infinity\"/\"-Infinity\", got \"" + v.text + "\"";
            return false;
        }
        f = static_cast<float>(d);
        return true;
    }
    if (v.kind != JsonValue::Kind::kNumber) {
        error = "expected a number";
        return false;
    }
    // Parse the text directly in the target precision: %.9g float text reads back bit-exact.
    if (single) {
        f = std::strtof(v.text.c_str(), nullptr);
        d = static_cast<double>(f);
    } else {
        d = std::strtod(v.text.c_str(), nullptr);
        f = static_cast<float>(d);
    }
    return true;
}

bool putElement(FieldType t, const JsonValue& v, uint8_t* p, std::string& error) {
    uint64_t bits = 0;
    switch (t) {
        case FieldType::kUint8: if (!integerOf(v, false, 0, 0xFFu, bits, error)) return false; wire::put(p, static_cast<uint8_t>(bits)); return true;
        case FieldType::kChar: if (!integerOf(v, false, 0, 0xFFu, bits, error)) return false; p[0] = static_cast<uint8_t>(bits); return true;
        case FieldType::kInt8: if (!integerOf(v, true, INT8_MIN, INT8_MAX, bits, error)) return false; wire::put(p, static_cast<int8_t>(bits)); return true;
        case FieldType::kUint16: if (!integerOf(v, false, 0, UINT16_MAX, bits, error)) return false; wire::put(p, static_cast<uint16_t>(bits)); return true;
        case FieldType::kInt16: if (!integerOf(v, true, INT16_MIN, INT16_MAX, bits, error)) return false; wire::put(p, static_cast<int16_t>(bits)); return true;
        case FieldType::kUint32: if (!integerOf(v, false, 0, UINT32_MAX, bits, error)) return false; wire::put(p, static_cast<uint32_t>(bits)); return true;
        case FieldType::kInt32: if (!integerOf(v, true, INT32_MIN, INT32_MAX, bits, error)) return false; wire::put(p, static_cast<int32_t>(bits)); return true;
        case FieldType::kUint64: if (!integerOf(v, false, 0, UINT64_MAX, bits, error)) return false; wire::put(p, bits); return true;
        case FieldType::kInt64: if (!integerOf(v, true, INT64_MIN, INT64_MAX, bits, error)) return false; wire::put(p, static_cast<int64_t>(bits)); return true;
        case FieldType::kFloat:
        case FieldType::kDouble: {
            double d = 0;
            float f = 0;
            if (!floatOf(v, t == FieldType::kFloat, d, f, error)) return false;
            if (t == FieldType::kFloat) {
                wire::put(p, f);
            } else {
                wire::put(p, d);
            }
            return true;
        }
    }
    return false;
}

bool putField(const FieldInfo& f, const JsonValue& v, uint8_t* payload, std::string& error) {
    uint8_t* p = payload + f.offset;
    const size_t size = mavlink_gen::fieldTypeSize(f.type);
    if (f.array_len == 0) return putElement(f.type, v, p, error);
    if (f.type == FieldType::kChar) {
        if (v.kind != JsonValue::Kind::kString) {
            error = "expected a string";
            return false;
        }
        if (v.text.size() > f.array_len) {
            error = "string of " + std::to_string(v.text.size()) + " bytes does not fit char[" +
                    std::to_string(f.array_len) + "]";
            return false;
        }
        std::memcpy(p, v.text.data(), v.text.size());
        return true;
    }
    if (v.kind != JsonValue::Kind::kArray) {
        error = "expected an array";
        return false;
    }
    if (v.items.size() > f.array_len) {
        error = "array of " + std::to_string(v.items.size()) + " items, at most " + std::to_string(f.array_len);
        return false;
    }
    for (size_t i = 0; i < v.items.size(); ++i) {
        if (!putElement(f.type, v.items[i], p + i * size, error)) {
            error = "item " + std::to_string(i) + ": " + error;
            return false;
        }
    }
    return true;
}

const FieldInfo* fieldNamed(const MessageInfo& info, const std::string& name) {
    for (size_t i = 0; i < info.field_count; ++i) {
        if (name == info.fields[i].name) return &info.fields[i];
    }
    return nullptr;
}

const MessageInfo* messageNamed(const std::string& name) {
    for (const MessageInfo& m : mavlink_gen::kMessageTable) {
        if (name == m.name) return &m;
    }
    return nullptr;
}

bool headerByte(const JsonValue& root, const char* key, uint8_t& out, std::string& error) {
    const JsonValue* v = root.find(key);
    if (v == nullptr) {
        out = 0;
        return true;
    }
    uint64_t bits = 0;
    if (!integerOf(*v, false, 0, 0xFFu, bits, error)) {
        error = std::string("\"") + key + "\": " + error;
        return false;
    }
    out = static_cast<uint8_t>(bits);
    return true;
}

// "msgid" is looked at first, so a decoded unknown frame ("name":"UNKNOWN") is refused by its id.
bool resolveMessage(const JsonValue& root, const MessageInfo*& info, std::string& error) {
    const JsonValue* name = root.find("name");
    const JsonValue* id = root.find("msgid");
    info = nullptr;
    if (id != nullptr) {
        uint64_t msgid = 0;
        if (!integerOf(*id, false, 0, 0xFFFFFFu, msgid, error)) {
            error = "\"msgid\": " + error;
            return false;
        }
        info = mavlink_gen::findMessage(static_cast<uint32_t>(msgid));
        if (info == nullptr) {
            error = "unknown msgid " + std::to_string(msgid);
            return false;
        }
    }
    if (name != nullptr) {
        const MessageInfo* byName = name->kind == JsonValue::Kind::kString ? messageNamed(name->text) : nullptr;
        if (byName == nullptr) {
            error = "unknown message name " + (name->kind == JsonValue::Kind::kString ? "\"" + name->text + "\"" : name->text);
            return false;
        }
        if (info != nullptr && info != byName) {
            error = "\"name\" and \"msgid\" name different messages";
            return false;
        }
        info = byName;
    }
    if (info == nullptr) {
        error = "needs \"name\" or \"msgid\"";
        return false;
    }
    return true;
}

bool knownTopLevelKey(const std::string& key) {
    static const char* const kKeys[] = {"seq", "sysid", "compid", "msgid", "name", "crc_ok",
                                        "signed", "fields", "link_id", "sign_ts"};
    for (const char* k : kKeys) {
        if (key == k) return true;
    }
    return false;
}

}  // namespace

std::string frameToJson(const mavlink_gen::FrameView& frame) {
    std::string out = "{";
    appendKeyNumber(out, "seq", frame.seq);
    out += ',';
    appendKeyNumber(out, "sysid", frame.sysid);
    out += ',';
    appendKeyNumber(out, "compid", frame.compid);
    out += ',';
    appendKeyNumber(out, "msgid", frame.msgid);
    out += ",\"name\":";
    appendJsonString(out, frame.info != nullptr ? frame.info->name : "UNKNOWN");
    out += frame.crc_checked ? ",\"crc_ok\":true" : ",\"crc_ok\":false";
    out += frame.is_signed ? ",\"signed\":true" : ",\"signed\":false";
    if (frame.is_signed) {
        out += ',';
        appendKeyNumber(out, "link_id", frame.linkId());
        out += ',';
        appendKeyNumber(out, "sign_ts", frame.signatureTimestamp());
    }
    out += ",\"fields\":{";
    if (frame.info != nullptr) {
        uint8_t full[mavlink_gen::kMaxPayloadLen] = {};
        std::memcpy(full, frame.payload.data(), frame.payload.size());  // zero-fill trimmed bytes
        for (size_t i = 0; i < frame.info->field_count; ++i) {
            const FieldInfo& f = frame.info->fields[i];
            if (i != 0) out += ',';
            appendJsonString(out, f.name);
            out += ':';
            appendField(out, f, full);
        }
    }
    out += '}';
    if (frame.info == nullptr) out += ",\"payload\":\"" + hex(frame.payload) + "\"";
    out += '}';
    return out;
}

std::string statsToJson(const mavlink_gen::ParserStats& s) {
    std::string out = "{\"summary\":{";
    const std::pair<const char*, uint32_t> rows[] = {
        {"frames_ok", s.frames_ok},         {"frames_v1", s.frames_v1},         {"frames_unknown", s.frames_unknown},
        {"crc_errors", s.crc_errors},       {"bad_lengths", s.bad_lengths},     {"bad_incompat", s.bad_incompat},
        {"seq_gaps", s.seq_gaps},           {"frames_lost", s.frames_lost},     {"bytes_skipped", s.bytes_skipped},
        {"stream_overflow", s.stream_overflow}};
    bool first = true;
    for (const auto& r : rows) {
        if (!first) out += ',';
        first = false;
        appendKeyNumber(out, r.first, r.second);
    }
    out += "}}";
    return out;
}

bool jsonToFrame(const std::string& line, EncodedLine& out, std::string& error) {
    out = EncodedLine{};
    if (line.find_first_not_of(" \t\r") == std::string::npos) {
        out.skipped = true;
        return true;
    }
    JsonValue root;
    if (!parseJson(line, root, error)) return false;
    if (root.kind != JsonValue::Kind::kObject) {
        error = "expected a JSON object";
        return false;
    }
    if (root.find("summary") != nullptr) {
        out.skipped = true;
        return true;
    }
    mavlink_gen::FrameHeader header;
    const MessageInfo* info = nullptr;
    if (!resolveMessage(root, info, error)) return false;
    for (const auto& m : root.members) {
        if (!knownTopLevelKey(m.first)) {
            error = "unknown key \"" + m.first + "\"";
            return false;
        }
    }
    if (!headerByte(root, "seq", header.seq, error) || !headerByte(root, "sysid", header.sysid, error) ||
        !headerByte(root, "compid", header.compid, error)) {
        return false;
    }
    uint8_t payload[mavlink_gen::kMaxPayloadLen] = {};
    if (const JsonValue* fields = root.find("fields")) {
        if (fields->kind != JsonValue::Kind::kObject) {
            error = "\"fields\" must be an object";
            return false;
        }
        for (const auto& m : fields->members) {
            const FieldInfo* f = fieldNamed(*info, m.first);
            if (f == nullptr) {
                error = std::string(info->name) + " has no field \"" + m.first + "\"";
                return false;
            }
            if (!putField(*f, m.second, payload, error)) {
                error = "field \"" + m.first + "\": " + error;
                return false;
            }
        }
    }
    uint8_t frame[mavlink_gen::kMaxFrameLen];
    const size_t n = mavlink_gen::encodeFrameV2(common::ByteSpan(frame, sizeof(frame)), header, info->msgid,
                                                info->crc_extra, payload, info->len, nullptr);
    out.frame.assign(frame, frame + n);
    return true;
}

}  // namespace kestrel_mavlink
