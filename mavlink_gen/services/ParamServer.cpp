// SPDX-License-Identifier: MIT
#include "mavlink_gen/services/ParamServer.hpp"

#include <cmath>
#include <cstring>

#include "mavlink_gen/services/StatusText.hpp"

namespace mavlink_gen::services {
namespace {
constexpr uint8_t kCompIdAll = 0;  // MAV_COMP_ID_ALL
constexpr int64_t kInt32Min = -2147483647 - 1;
constexpr int64_t kInt32Max = 2147483647;

size_t idLength(const char* id, size_t max_len) noexcept {
    size_t n = 0;
    while (n < max_len && id[n] != '\0') ++n;
    return n;
}

bool finite(double v) noexcept { return v == v && v <= 1.0e300 && v >= -1.0e300; }
}  // namespace

const char* setResultText(SetResult r) noexcept {
    switch (r) {
        case SetResult::kOk: return "ok";
        case SetResult::kUnknownName: return "unknown parameter";
        case SetResult::kTypeMismatch: return "type mismatch";
        case SetResult::kNotFinite: return "not a finite number";
        case SetResult::kNotInteger: return "not an integer";
        case SetResult::kOutOfRange: return "out of range";
        case SetResult::kRejected: return "rejected";
    }
    return "?";
}

common::Status ParamServer::init() noexcept {
    m_ready = false;
    if (m_table.size() > kMaxParams) return common::Status::kInvalid;
    for (size_t i = 0; i < m_table.size(); ++i) {
        const ParamDesc& d = m_table[i];
        if (d.name == nullptr) return common::Status::kInvalid;
        const bool accessor = d.storage == ParamDesc::Storage::kAccessor;
        if (accessor ? (d.get == nullptr || d.set == nullptr) : d.ptr == nullptr) return common::Status::kInvalid;
        const size_t len = idLength(d.name, kIdLen + 1);
        if (len == 0 || len > kIdLen) return common::Status::kInvalid;
        if (!(d.min <= d.default_value && d.default_value <= d.max)) return common::Status::kInvalid;
        for (size_t j = 0; j < i; ++j) {
            if (std::strcmp(m_table[j].name, d.name) == 0) return common::Status::kInvalid;
        }
    }
    for (size_t i = 0; i < m_table.size(); ++i) store(i, static_cast<double>(m_table[i].default_value));
    m_ready = true;
    return common::Status::kOk;
}

int ParamServer::find(const char* id, size_t max_len) const noexcept {
    const size_t len = idLength(id, max_len < kIdLen ? max_len : kIdLen);
    for (size_t i = 0; i < count(); ++i) {
        const char* name = m_table[i].name;
        if (idLength(name, kIdLen) == len && std::strncmp(name, id, len) == 0) return static_cast<int>(i);
    }
    return -1;
}

double ParamServer::value(size_t index) const noexcept {
    const ParamDesc& d = m_table[index];
    switch (d.storage) {
        case ParamDesc::Storage::kFloat: return static_cast<double>(*static_cast<const float*>(d.ptr));
        case ParamDesc::Storage::kInt32: return static_cast<double>(*static_cast<const int32_t*>(d.ptr));
        case ParamDesc::Storage::kUint8: return static_cast<double>(*static_cast<const uint8_t*>(d.ptr));
        case ParamDesc::Storage::kBool: return *static_cast<const bool*>(d.ptr) ? 1.0 : 0.0;
        case ParamDesc::Storage::kAccessor: return static_cast<double>(d.get(d.ptr, d.key));
    }
    return 0.0;
}

void ParamServer::store(size_t index, double v) noexcept {
    const ParamDesc& d = m_table[index];
    switch (d.storage) {
        case ParamDesc::Storage::kFloat: *static_cast<float*>(d.ptr) = static_cast<float>(v); break;
        case ParamDesc::Storage::kInt32: *static_cast<int32_t*>(d.ptr) = static_cast<int32_t>(v); break;
        case ParamDesc::Storage::kUint8: *static_cast<uint8_t*>(d.ptr) = static_cast<uint8_t>(v); break;
        case ParamDesc::Storage::kBool: *static_cast<bool*>(d.ptr) = v != 0.0; break;
        case ParamDesc::Storage::kAccessor: d.set(d.ptr, d.key, static_cast<float>(v)); break;
    }
}

float ParamServer::wireValue(size_t index) const noexcept {
    const ParamDesc& d = m_table[index];
    if (d.type == ParamType::kReal32) return static_cast<float>(value(index));
    // Bytewise: the integer's little-endian bytes in the float field (uint8: byte 0, rest zero).
    const int32_t i = static_cast<int32_t>(value(index));
    const uint32_t u = d.type == ParamType::kUint8 ? static_cast<uint32_t>(i) & 0xFFu : static_cast<uint32_t>(i);
    uint8_t bytes[4] = {static_cast<uint8_t>(u), static_cast<uint8_t>(u >> 8), static_cast<uint8_t>(u >> 16),
                        static_cast<uint8_t>(u >> 24)};
    float f;
    std::memcpy(&f, bytes, sizeof f);
    return f;
}

ParamValue ParamServer::paramValue(size_t index) const noexcept {
    ParamValue v;
    const char* name = m_table[index].name;
    std::memcpy(v.param_id, name, idLength(name, kIdLen));  // no NUL when all 16 are used
    v.param_value = wireValue(index);
    v.param_type = static_cast<uint8_t>(m_table[index].type);
    v.param_count = static_cast<uint16_t>(count());
    v.param_index = static_cast<uint16_t>(index);
    return v;
}

SetResult ParamServer::setValue(size_t index, double v, const char** why) noexcept {
    const char* reason = nullptr;
    SetResult r = SetResult::kOk;
    if (index >= count()) {
        r = SetResult::kUnknownName;
    } else {
        const ParamDesc& d = m_table[index];
        if (!finite(v)) {
            r = SetResult::kNotFinite;
        } else if (d.type == ParamType::kReal32) {
            // Compare as the float that will be stored, so a value printed from the float limit
            // itself is inside the range.
            const float f = static_cast<float>(v);
            if (!finite(static_cast<double>(f))) r = SetResult::kNotFinite;
            else if (f < d.min || f > d.max) r = SetResult::kOutOfRange;
            else if (d.integral && std::floor(f) != f) r = SetResult::kNotInteger;
            else v = static_cast<double>(f);
        } else if (v < static_cast<double>(kInt32Min) || v > static_cast<double>(kInt32Max)) {
            r = SetResult::kOutOfRange;
        } else if (static_cast<double>(static_cast<int64_t>(v)) != v) {
            r = SetResult::kNotInteger;
        } else if (v < static_cast<double>(d.min) || v > static_cast<double>(d.max)) {
            r = SetResult::kOutOfRange;
        }
        if (r == SetResult::kOk) {
            const double old = value(index);
            store(index, v);
            if (m_accept != nullptr && !m_accept(m_ctx, &reason)) {
                store(index, old);
                r = SetResult::kRejected;
            } else if (value(index) != old) {
                ++m_changes;
            }
        }
    }
    if (why != nullptr) *why = reason != nullptr ? reason : setResultText(r);
    return r;
}

SetResult ParamServer::setWire(size_t index, float wire_value, uint8_t wire_type, const char** why) noexcept {
    if (index >= count() || wire_type != static_cast<uint8_t>(m_table[index].type)) {
        const SetResult r = index >= count() ? SetResult::kUnknownName : SetResult::kTypeMismatch;
        if (why != nullptr) *why = setResultText(r);
        return r;
    }
    if (m_table[index].type == ParamType::kReal32) return setValue(index, static_cast<double>(wire_value), why);
    uint8_t bytes[4];
    std::memcpy(bytes, &wire_value, sizeof bytes);
    const uint32_t u = static_cast<uint32_t>(bytes[0]) | (static_cast<uint32_t>(bytes[1]) << 8) |
                       (static_cast<uint32_t>(bytes[2]) << 16) | (static_cast<uint32_t>(bytes[3]) << 24);
    // UINT8 reads byte 0 only, as QGroundControl's union does.
    const double v = m_table[index].type == ParamType::kUint8 ? static_cast<double>(u & 0xFFu)
                                                              : static_cast<double>(static_cast<int32_t>(u));
    return setValue(index, v, why);
}

bool ParamServer::forUs(uint8_t target_sys, uint8_t target_comp, bool allow_broadcast) const noexcept {
    if (!m_ready) return false;
    if (allow_broadcast) {
        return (target_sys == m_sysid || target_sys == 0) && (target_comp == m_compid || target_comp == kCompIdAll);
    }
    return target_sys == m_sysid && target_comp == m_compid;
}

bool ParamServer::onFrame(const FrameView& f, uint64_t now_us, ParamTransport& out) noexcept {
    if (!f.crc_checked) return false;
    if (f.msgid == ParamRequestList::kMsgId) {
        ParamRequestList m;
        unpack(f.payload.data(), f.payload.size(), m);
        if (!forUs(m.target_system, m.target_component, true)) return false;
        m_listActive = true;  // a new request restarts the stream from the first parameter
        m_listNext = 0;
        m_listDueUs = now_us;
        update(now_us, out);
        return true;
    }
    if (f.msgid == ParamRequestRead::kMsgId) {
        ParamRequestRead m;
        unpack(f.payload.data(), f.payload.size(), m);
        if (!forUs(m.target_system, m.target_component, true)) return false;
        handleRead(m, out);
        return true;
    }
    if (f.msgid == ParamSet::kMsgId) {
        ParamSet m;
        unpack(f.payload.data(), f.payload.size(), m);
        if (!forUs(m.target_system, m.target_component, false)) return false;
        handleSet(m, out);
        return true;
    }
    return false;
}

void ParamServer::handleRead(const ParamRequestRead& r, ParamTransport& out) noexcept {
    const int index = r.param_index == -1 ? find(r.param_id, kIdLen) : r.param_index;
    if (index < 0 || static_cast<size_t>(index) >= count()) {
        ++m_unknown;  // PX4 does not answer an unknown parameter; the requester times out
        return;
    }
    out.sendParamValue(paramValue(static_cast<size_t>(index)));
}

void ParamServer::handleSet(const ParamSet& s, ParamTransport& out) noexcept {
    const int index = find(s.param_id, kIdLen);
    const char* why = nullptr;
    const SetResult r = index < 0 ? SetResult::kUnknownName
                                  : setWire(static_cast<size_t>(index), s.param_value, s.param_type, &why);
    if (r != SetResult::kOk) {
        ++m_refused;
        TextBuilder t;
        t.add("param ").add(s.param_id, kIdLen).add(" refused: ").add(why != nullptr ? why : setResultText(r));
        if (r == SetResult::kOutOfRange) {
            const ParamDesc& d = m_table[static_cast<size_t>(index)];
            t.add(" [").addNumber(static_cast<double>(d.min)).add(", ").addNumber(static_cast<double>(d.max)).add(']');
        }
        out.sendStatusText(static_cast<uint8_t>(Severity::kWarning), t.c_str());
    }
    // Accepted or refused, the sender learns the value now in force (it retries otherwise).
    if (index >= 0) out.sendParamValue(paramValue(static_cast<size_t>(index)));
}

void ParamServer::update(uint64_t now_us, ParamTransport& out) noexcept {
    uint8_t sent = 0;
    while (m_listActive && m_listNext < count() && now_us >= m_listDueUs && sent < kListBurst) {
        out.sendParamValue(paramValue(m_listNext));
        ++m_listNext;
        ++sent;
        m_listDueUs += kListIntervalUs;
    }
    if (m_listNext >= count()) m_listActive = false;
    // A late caller does not get a burst for all the time it missed.
    if (m_listActive && m_listDueUs < now_us) m_listDueUs = now_us + kListIntervalUs;
}

}  // namespace mavlink_gen::services
