// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

namespace vision {

// A fixed buffer for one human-readable error ("arena too small: needs 123 bytes, has 100"),
// built without printf or heap so init-time errors can name their numbers in core code.
class ErrorText {
public:
    static constexpr size_t kCapacity = 160;

    void clear() noexcept {
        m_length = 0;
        m_text[0] = '\0';
    }
    ErrorText& add(const char* s) noexcept {
        while (s != nullptr && *s != '\0' && m_length + 1 < kCapacity) m_text[m_length++] = *s++;
        m_text[m_length] = '\0';
        return *this;
    }
    ErrorText& addNumber(uint64_t v) noexcept {
        char digits[20];
        size_t n = 0;
        do {
            digits[n++] = static_cast<char>('0' + static_cast<int>(v % 10u));
            v /= 10u;
        } while (v != 0 && n < sizeof digits);
        while (n > 0 && m_length + 1 < kCapacity) m_text[m_length++] = digits[--n];
        m_text[m_length] = '\0';
        return *this;
    }
    ErrorText& addSigned(int64_t v) noexcept {
        if (v < 0) {
            add("-");
            return addNumber(static_cast<uint64_t>(-(v + 1)) + 1u);
        }
        return addNumber(static_cast<uint64_t>(v));
    }
    const char* text() const noexcept { return m_text; }
    bool empty() const noexcept { return m_length == 0; }

private:
    char m_text[kCapacity] = {};
    size_t m_length = 0;
};

}  // namespace vision
