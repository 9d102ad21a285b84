// SPDX-License-Identifier: MIT
#include "tools/kestrel-mavlink/Json.hpp"

#include <cstdio>

namespace kestrel_mavlink {
namespace {

constexpr int kMaxDepth = 32;

class Reader {
public:
    explicit Reader(const std::string& text) : m_text(text) {}

    bool parse(JsonValue& out, std::string& error) {
        if (!value(out, 0)) {
            error = m_error;
            return false;
        }
        skipSpace();
        if (m_pos != m_text.size()) {
            error = at("unexpected text after the JSON value");
            return false;
        }
        return true;
    }

private:
    std::string at(const std::string& what) const {
        return "column " + std::to_string(m_pos + 1) + ": " + what;
    }
    bool fail(const std::string& what) {
        m_error = at(what);
        return false;
    }
    void skipSpace() {
        while (m_pos < m_text.size() &&
               (m_text[m_pos] == ' ' || m_text[m_pos] == '\t' || m_text[m_pos] == '\r' || m_text[m_pos] == '\n')) {
            ++m_pos;
        }
    }
    bool literal(const char* word) {
        const std::string w(word);
        if (m_text.compare(m_pos, w.size(), w) != 0) return fail("expected a JSON value");
        m_pos += w.size();
        return true;
    }

    bool value(JsonValue& out, int depth) {
        if (depth > kMaxDepth) return fail("nested too deeply");
        skipSpace();
        if (m_pos >= m_text.size()) return fail("unexpected end of input");
        const char c = m_text[m_pos];
        if (c == '{') return object(out, depth);
        if (c == '[') return array(out, depth);
        if (c == '"') {
            out.kind = JsonValue::Kind::kString;
            return string(out.text);
        }
        if (c == 't' || c == 'f') {
            out.kind = JsonValue::Kind::kBool;
            out.boolean = c == 't';
            return literal(c == 't' ? "true" : "false");
        }
        if (c == 'n') {
            out.kind = JsonValue::Kind::kNull;
            return literal("null");
        }
        return number(out);
    }

    bool number(JsonValue& out) {
        const size_t start = m_pos;
        if (m_pos < m_text.size() && m_text[m_pos] == '-') ++m_pos;
        const size_t digits = m_pos;
        while (m_pos < m_text.size() && isDigit(m_text[m_pos])) ++m_pos;
        if (m_pos == digits) return fail("expected a JSON value");
        if (m_text[digits] == '0' && m_pos - digits > 1) return fail("leading zero in number");
        if (m_pos < m_text.size() && m_text[m_pos] == '.') {
            ++m_pos;
            const size_t frac = m_pos;
            while (m_pos < m_text.size() && isDigit(m_text[m_pos])) ++m_pos;
            if (m_pos == frac) return fail("digit expected after '.'");
        }
        if (m_pos < m_text.size() && (m_text[m_pos] == 'e' || m_text[m_pos] == 'E')) {
            ++m_pos;
            if (m_pos < m_text.size() && (m_text[m_pos] == '+' || m_text[m_pos] == '-')) ++m_pos;
            const size_t exp = m_pos;
            while (m_pos < m_text.size() && isDigit(m_text[m_pos])) ++m_pos;
            if (m_pos == exp) return fail("digit expected in exponent");
        }
        out.kind = JsonValue::Kind::kNumber;
        out.text = m_text.substr(start, m_pos - start);
        return true;
    }

    static bool isDigit(char c) { return c >= '0' && c <= '9'; }

    bool hex4(unsigned& v) {
        if (m_pos + 4 > m_text.size()) return fail("short \\u escape");
        v = 0;
        for (int i = 0; i < 4; ++i) {
            const char c = m_text[m_pos++];
            v <<= 4;
            if (c >= '0' && c <= '9') v |= static_cast<unsigned>(c - '0');
            else if (c >= 'a' && c <= 'f') v |= static_cast<unsigned>(c - 'a' + 10);
            else if (c >= 'A' && c <= 'F') v |= static_cast<unsigned>(c - 'A' + 10);
            else return fail("bad hex digit in \\u escape");
        }
        return true;
    }

    // \u0000..\u00FF stand for that byte (what appendJsonString writes); higher code points are
    // written as UTF-8.
    static void putCodePoint(std::string& s, unsigned cp) {
        if (cp <= 0xFF) {
            s.push_back(static_cast<char>(cp));
        } else if (cp <= 0x7FF) {
            s.push_back(static_cast<char>(0xC0 | (cp >> 6)));
            s.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
        } else {
            s.push_back(static_cast<char>(0xE0 | (cp >> 12)));
            s.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
            s.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
        }
    }

    bool string(std::string& s) {
        ++m_pos;  // opening quote
        s.clear();
        while (true) {
            if (m_pos >= m_text.size()) return fail("unterminated string");
            const char c = m_text[m_pos++];
            if (c == '"') return true;
            if (static_cast<unsigned char>(c) < 0x20) return fail("control character in string");
            if (c != '\\') {
                s.push_back(c);
                continue;
            }
            if (m_pos >= m_text.size()) return fail("unterminated escape");
            const char e = m_text[m_pos++];
            switch (e) {
                case '"': s.push_back('"'); break;
                case '\\': s.push_back('\\'); break;
                case '/': s.push_back('/'); break;
                case 'b': s.push_back('\b'); break;
                case 'f': s.push_back('\f'); break;
                case 'n': s.push_back('\n'); break;
                case 'r': s.push_back('\r'); break;
                case 't': s.push_back('\t'); break;
                case 'u': {
                    unsigned cp = 0;
                    if (!hex4(cp)) return false;
                    putCodePoint(s, cp);
                    break;
                }
                default: return fail(std::string("unknown escape \\") + e);
            }
        }
    }

    bool array(JsonValue& out, int depth) {
        out.kind = JsonValue::Kind::kArray;
        ++m_pos;
        skipSpace();
        if (m_pos < m_text.size() && m_text[m_pos] == ']') {
            ++m_pos;
            return true;
        }
        while (true) {
            JsonValue item;
            if (!value(item, depth + 1)) return false;
            out.items.push_back(std::move(item));
            skipSpace();
            if (m_pos >= m_text.size()) return fail("unterminated array");
            const char c = m_text[m_pos++];
            if (c == ']') return true;
            if (c != ',') return fail("expected ',' or ']' in array");
        }
    }

    bool object(JsonValue& out, int depth) {
        out.kind = JsonValue::Kind::kObject;
        ++m_pos;
        skipSpace();
        if (m_pos < m_text.size() && m_text[m_pos] == '}') {
            ++m_pos;
            return true;
        }
        while (true) {
            skipSpace();
            if (m_pos >= m_text.size() || m_text[m_pos] != '"') return fail("expected a key string");
            std::string key;
            if (!string(key)) return false;
            if (out.find(key) != nullptr) return fail("duplicate key \"" + key + "\"");
            skipSpace();
            if (m_pos >= m_text.size() || m_text[m_pos] != ':') return fail("expected ':' after key");
            ++m_pos;
            JsonValue v;
            if (!value(v, depth + 1)) return false;
            out.members.emplace_back(std::move(key), std::move(v));
            skipSpace();
            if (m_pos >= m_text.size()) return fail("unterminated object");
            const char c = m_text[m_pos++];
            if (c == '}') return true;
            if (c != ',') return fail("expected ',' or '}' in object");
        }
    }

    const std::string& m_text;
    size_t m_pos = 0;
    std::string m_error;
};

}  // namespace

const JsonValue* JsonValue::find(const std::string& key) const {
    for (const auto& m : members) {
        if (m.first == key) return &m.second;
    }
    return nullptr;
}

bool parseJson(const std::string& text, JsonValue& out, std::string& error) {
    out = JsonValue{};
    return Reader(text).parse(out, error);
}

void appendJsonString(std::string& out, const std::string& s) {
    out.push_back('"');
    for (const char ch : s) {
        const unsigned char c = static_cast<unsigned char>(ch);
        if (c == '"' || c == '\\') {
            out.push_back('\\');
            out.push_back(ch);
        } else if (c >= 0x20 && c < 0x7F) {
            out.push_back(ch);
        } else {
            char buf[8];
            std::snprintf(buf, sizeof(buf), "\\u%04x", c);
            out += buf;
        }
    }
    out.push_back('"');
}

}  // namespace kestrel_mavlink
