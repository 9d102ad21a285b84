// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Span.hpp"
#include "common/Status.hpp"
#include "mavlink/Messages.hpp"
#include "mavlink_gen/Frame.hpp"

// MAVLink parameter microservice (https://mavlink.io/en/services/parameter.html) over a fixed,
// caller-built table of descriptors pointing into a caller-owned struct. The server knows no
// tunables itself: the firmware builds the table over guidance::Params, so mavlink_gen does not
// depend on guidance.
//
// Wire encoding: PARAM_VALUE / PARAM_SET carry a float. REAL32 parameters send the float itself;
// integer parameters are "bytewise": the integer's little-endian bytes copied into the float
// field (MAV_PROTOCOL_CAPABILITY_PARAM_ENCODE_BYTEWISE, what PX4 and QGroundControl use).
namespace mavlink_gen::services {

// MAV_PARAM_TYPE values the server supports.
enum class ParamType : uint8_t { kUint8 = 1, kInt32 = 6, kReal32 = 9 };

// Access through functions instead of a pointer (a table such as guidance::paramInfo() that
// reaches each value by index): get/set receive the descriptor's ctx and key.
using ParamGetFn = float (*)(const void* ctx, size_t key);
using ParamSetFn = void (*)(void* ctx, size_t key, float value);

// One tunable. Build with realParam / int32Param / uint8Param / boolParam / accessorParam.
struct ParamDesc {
    enum class Storage : uint8_t { kFloat, kInt32, kUint8, kBool, kAccessor };
    const char* name = nullptr;  // at most 16 characters (MAVLink param_id)
    ParamType type = ParamType::kReal32;
    Storage storage = Storage::kFloat;
    void* ptr = nullptr;         // float*, int32_t*, uint8_t* or bool* per storage; ctx for kAccessor
    float min = 0.0f;            // inclusive range; integers are compared exactly
    float max = 0.0f;
    float default_value = 0.0f;
    bool integral = false;       // REAL32 that must hold a whole number (a count, a flag, an enum)
    ParamGetFn get = nullptr;    // kAccessor only
    ParamSetFn set = nullptr;
    size_t key = 0;
};

inline ParamDesc realParam(const char* name, float* p, float min, float max, float def) noexcept {
    return ParamDesc{name, ParamType::kReal32, ParamDesc::Storage::kFloat, p, min, max, def};
}
inline ParamDesc int32Param(const char* name, int32_t* p, int32_t min, int32_t max, int32_t def) noexcept {
    return ParamDesc{name, ParamType::kInt32, ParamDesc::Storage::kInt32, p, static_cast<float>(min),
                     static_cast<float>(max), static_cast<float>(def)};
}
// uint8_t storage, also for `enum class X : uint8_t` fields (pass reinterpret_cast<uint8_t*>(&e)).
inline ParamDesc uint8Param(const char* name, uint8_t* p, uint8_t min, uint8_t max, uint8_t def) noexcept {
    return ParamDesc{name, ParamType::kUint8, ParamDesc::Storage::kUint8, p, static_cast<float>(min),
                     static_cast<float>(max), static_cast<float>(def)};
}
// A bool shown as UINT8 0/1.
inline ParamDesc boolParam(const char* name, bool* p, bool def) noexcept {
    return ParamDesc{name, ParamType::kUint8, ParamDesc::Storage::kBool, p, 0.0f, 1.0f, def ? 1.0f : 0.0f};
}

// A REAL32 value reached through get/set(ctx, key); integral: only whole numbers are accepted.
inline ParamDesc accessorParam(const char* name, void* ctx, size_t key, ParamGetFn get, ParamSetFn set, float min,
                               float max, float def, bool integral = false) noexcept {
    return ParamDesc{name, ParamType::kReal32, ParamDesc::Storage::kAccessor, ctx, min, max, def, integral,
                     get, set, key};
}

// Why a set did not take. kOk also covers "same value again".
enum class SetResult : uint8_t { kOk, kUnknownName, kTypeMismatch, kNotFinite, kNotInteger, kOutOfRange, kRejected };
const char* setResultText(SetResult r) noexcept;

// Where replies go (the firmware frames them onto the router's local link).
class ParamTransport {
public:
    virtual void sendParamValue(const ParamValue& v) noexcept = 0;
    // severity is MAV_SEVERITY; text may be longer than one STATUSTEXT (StatusTextQueue chunks it).
    virtual void sendStatusText(uint8_t severity, const char* text) noexcept = 0;

protected:
    ~ParamTransport() = default;
};

class ParamServer {
public:
    static constexpr size_t kMaxParams = 256;      // a sanity cap on the caller's table (param_index is 16-bit)
    static constexpr uint64_t kListIntervalUs = 2000;  // one PARAM_VALUE per 2 ms while listing
    static constexpr uint8_t kListBurst = 4;       // at most this many per update() call
    static constexpr size_t kIdLen = 16;

    // After the range check passes and the value is stored, accept may look at the whole struct
    // (guidance::validate) and refuse, giving a reason; the old value is then restored.
    using AcceptFn = bool (*)(void* ctx, const char** why);

    ParamServer(uint8_t own_sysid, uint8_t own_compid, common::Span<const ParamDesc> table,
                AcceptFn accept = nullptr, void* accept_ctx = nullptr) noexcept
        : m_sysid(own_sysid), m_compid(own_compid), m_table(table), m_accept(accept), m_ctx(accept_ctx) {}

    // Checks the table (names 1..16 chars and unique, storage set, min <= default <= max, at most
    // kMaxParams) and writes every default. kInvalid: the table is unusable; nothing is served.
    [[nodiscard]] common::Status init() noexcept;

    // Feeds a received frame; returns true when it was a parameter request for us.
    bool onFrame(const FrameView& f, uint64_t now_us, ParamTransport& out) noexcept;
    // Streams a pending PARAM_REQUEST_LIST, rate-limited; call every cycle.
    void update(uint64_t now_us, ParamTransport& out) noexcept;

    // The checked set path that PARAM_SET and file loading share. value is the number itself
    // (not bytewise); integers must be integral. why (optional) receives a reason on refusal.
    SetResult setValue(size_t index, double value, const char** why = nullptr) noexcept;
    SetResult setWire(size_t index, float wire_value, uint8_t wire_type, const char** why = nullptr) noexcept;

    size_t count() const noexcept { return m_ready ? m_table.size() : 0; }
    const ParamDesc& desc(size_t index) const noexcept { return m_table[index]; }
    // Index of a name given as up to 16 chars (need not be NUL-terminated); -1 if unknown.
    int find(const char* id, size_t max_len = kIdLen) const noexcept;
    double value(size_t index) const noexcept;   // current value as a number
    float wireValue(size_t index) const noexcept;  // as sent in PARAM_VALUE (bytewise for ints)
    ParamValue paramValue(size_t index) const noexcept;

    // Persistence: changeCount() goes up on every accepted change of a value; the firmware saves
    // when it differs from what it saved last and calls markSaved(changeCount()).
    uint32_t changeCount() const noexcept { return m_changes; }
    bool dirty() const noexcept { return m_changes != m_saved; }
    void markSaved(uint32_t change_count) noexcept { m_saved = change_count; }

    bool listing() const noexcept { return m_listNext < m_table.size() && m_listActive; }
    uint32_t unknownRequests() const noexcept { return m_unknown; }
    uint32_t refusedSets() const noexcept { return m_refused; }
    uint8_t sysid() const noexcept { return m_sysid; }
    uint8_t compid() const noexcept { return m_compid; }

private:
    bool forUs(uint8_t target_sys, uint8_t target_comp, bool allow_broadcast) const noexcept;
    void handleSet(const ParamSet& s, ParamTransport& out) noexcept;
    void handleRead(const ParamRequestRead& r, ParamTransport& out) noexcept;
    void store(size_t index, double v) noexcept;

    uint8_t m_sysid;
    uint8_t m_compid;
    common::Span<const ParamDesc> m_table;
    AcceptFn m_accept;
    void* m_ctx;
    bool m_ready = false;
    bool m_listActive = false;
    size_t m_listNext = 0;
    uint64_t m_listDueUs = 0;
    uint32_t m_changes = 0;
    uint32_t m_saved = 0;
    uint32_t m_unknown = 0;
    uint32_t m_refused = 0;
};

}  // namespace mavlink_gen::services
