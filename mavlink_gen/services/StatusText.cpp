// SPDX-License-Identifier: MIT
#include "mavlink_gen/services/StatusText.hpp"

namespace mavlink_gen::services {

TextBuilder& TextBuilder::add(const char* s, size_t max_len) noexcept {
    for (size_t i = 0; i < max_len && s[i] != '\0'; ++i) add(s[i]);
    return *this;
}

TextBuilder& TextBuilder::add(const char* s) noexcept { return add(s, kCapacity + 1); }

TextBuilder& TextBuilder::add(char c) noexcept {
    if (m_len >= kCapacity) {
        m_truncated = true;
        return *this;
    }
    m_buf[m_len++] = c;
    m_buf[m_len] = '\0';
    return *this;
}

TextBuilder& TextBuilder::addInt(int64_t v) noexcept {
    // Magnitude as unsigned so INT64_MIN has no overflow.
    uint64_t mag = v < 0 ? 0u - static_cast<uint64_t>(v) : static_cast<uint64_t>(v);
    if (v < 0) add('-');
    char digits[20];
    size_t n = 0;
    do {
        digits[n++] = static_cast<char>('0' + static_cast<int>(mag % 10u));
        mag /= 10u;
    } while (mag != 0 && n < sizeof digits);
    while (n > 0) add(digits[--n]);
    return *this;
}

TextBuilder& TextBuilder::addNumber(double v, uint8_t decimals) noexcept {
    if (v != v) return add("nan");
    if (v > 9.0e18 || v < -9.0e18) return add(v > 0 ? "big" : "-big");
    if (decimals > 9) decimals = 9;
    uint64_t scale = 1;
    for (uint8_t i = 0; i < decimals; ++i) scale *= 10u;
    const bool negative = v < 0;
    const double mag = negative ? -v : v;
    // Round once at the last decimal, then split: 0.9996 with 3 decimals is "1".
    const double scaled = mag * static_cast<double>(scale) + 0.5;
    if (scaled > 1.8e19) return add(negative ? "-big" : "big");
    const uint64_t fixed = static_cast<uint64_t>(scaled);
    uint64_t whole = fixed / scale;
    uint64_t frac = fixed % scale;
    if (negative && fixed != 0) add('-');
    addInt(static_cast<int64_t>(whole));
    if (frac == 0) return *this;
    uint8_t digits = decimals;
    while (frac % 10u == 0) {
        frac /= 10u;
        --digits;
    }
    add('.');
    char out[9];
    for (uint8_t i = digits; i > 0; --i) {
        out[i - 1] = static_cast<char>('0' + static_cast<int>(frac % 10u));
        frac /= 10u;
    }
    return add(out, digits);
}

common::Status StatusTextQueue::post(Severity severity, const char* text) noexcept {
    size_t len = 0;
    while (text[len] != '\0' && len < TextBuilder::kCapacity) ++len;
    if (text[len] != '\0') ++m_truncated;
    // A single message needs no terminator; chunks need one in the last chunk.
    size_t chunks = len <= kTextLen ? 1 : len / kTextLen + 1;
    if (chunks > m_queue.capacity() - m_queue.size()) {
        ++m_dropped;
        return common::Status::kFull;
    }
    uint16_t id = 0;
    if (chunks > 1) {
        id = m_nextId++;
        if (m_nextId == 0) m_nextId = 1;  // 0 means "not chunked"
    }
    for (size_t c = 0; c < chunks; ++c) {
        Statustext st;
        st.severity = static_cast<uint8_t>(severity);
        st.id = id;
        st.chunk_seq = static_cast<uint8_t>(c);
        for (size_t i = 0; i < kTextLen && c * kTextLen + i < len; ++i) st.text[i] = text[c * kTextLen + i];
        (void)m_queue.push(st);  // room was checked above
    }
    ++m_posted;
    return common::Status::kOk;
}

namespace events {
namespace {
void post(StatusTextQueue& q, Severity s, const TextBuilder& t) noexcept { (void)q.post(s, t.c_str()); }
}  // namespace

void modeChanged(StatusTextQueue& q, const char* from, const char* to) noexcept {
    TextBuilder t;
    t.add("kestrel: mode ").add(from).add(" -> ").add(to);
    post(q, Severity::kInfo, t);
}

void targetAcquired(StatusTextQueue& q, uint32_t track_id, float range_m) noexcept {
    TextBuilder t;
    t.add("kestrel: target ").addInt(track_id).add(" acquired at ").addNumber(static_cast<double>(range_m), 1).add(" m");
    post(q, Severity::kNotice, t);
}

void targetLost(StatusTextQueue& q, uint32_t track_id) noexcept {
    TextBuilder t;
    t.add("kestrel: target ").addInt(track_id).add(" lost");
    post(q, Severity::kNotice, t);
}

void fault(StatusTextQueue& q, const char* what) noexcept {
    TextBuilder t;
    t.add("kestrel fault: ").add(what);
    post(q, Severity::kCritical, t);
}
}  // namespace events

}  // namespace mavlink_gen::services
