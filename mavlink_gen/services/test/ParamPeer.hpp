// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "mavlink_gen/services/ParamServer.hpp"
#include "mavlink_gen/services/test/Peer.hpp"

namespace services_test {

// A small tunables struct and its table, shaped like the firmware's over guidance::Params.
struct Tunables {
    float k1 = 0.0f;
    float alt_min_m = 0.0f;
    float alt_max_m = 0.0f;
    float speed16 = 0.0f;
    int32_t count = 0;
    uint8_t profile = 0;
    bool has_net = true;
};

inline bool altitudesOrdered(void* ctx, const char** why) {
    const Tunables* t = static_cast<const Tunables*>(ctx);
    if (t->alt_min_m < t->alt_max_m) return true;
    *why = "KST_ALT_MIN must be below KST_ALT_MAX";
    return false;
}

struct ParamFixture {
    Tunables t;
    mavlink_gen::services::ParamDesc table[7] = {
        mavlink_gen::services::realParam("KST_K1", &t.k1, 0.0f, 10.0f, 1.5f),
        mavlink_gen::services::realParam("KST_ALT_MIN", &t.alt_min_m, 0.0f, 100.0f, 2.0f),
        mavlink_gen::services::realParam("KST_ALT_MAX", &t.alt_max_m, 0.0f, 100.0f, 60.0f),
        mavlink_gen::services::realParam("KST_SPEED_MAX_XY", &t.speed16, 0.5f, 20.0f, 5.0f),  // 16 chars
        mavlink_gen::services::int32Param("KST_COUNT", &t.count, -100, 100000, 7),
        mavlink_gen::services::uint8Param("KST_PROFILE", &t.profile, 0, 1, 1),
        mavlink_gen::services::boolParam("KST_HAS_NET", &t.has_net, false),
    };
    mavlink_gen::services::ParamServer server{1, 191, common::Span<const mavlink_gen::services::ParamDesc>(table),
                                              altitudesOrdered, &t};
};

// Records what the server sends.
struct ParamRecorder : mavlink_gen::services::ParamTransport {
    std::vector<mavlink_gen::ParamValue> values;
    std::vector<std::pair<uint8_t, std::string>> texts;
    void sendParamValue(const mavlink_gen::ParamValue& v) noexcept override { values.push_back(v); }
    void sendStatusText(uint8_t severity, const char* text) noexcept override { texts.emplace_back(severity, text); }
};

inline float bytewise(int32_t v) {
    float f;
    std::memcpy(&f, &v, sizeof f);  // test hosts are little-endian, as the wire is
    return f;
}
inline int32_t fromBytewise(float f) {
    int32_t v;
    std::memcpy(&v, &f, sizeof v);
    return v;
}
inline std::string idOf(const mavlink_gen::ParamValue& v) { return std::string(v.param_id, strnlen(v.param_id, 16)); }
inline void setId(char (&id)[16], const char* name) {
    std::memset(id, 0, sizeof id);
    std::memcpy(id, name, strnlen(name, 16));
}

}  // namespace services_test
