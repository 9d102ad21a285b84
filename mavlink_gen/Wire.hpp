// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

// Little-endian field access for generated pack/unpack. Written with shifts, not casts of the
// buffer, so it is alignment-safe and correct on any host byte order.
namespace mavlink_gen {
namespace wire {

template <typename U>
inline void putUnsigned(uint8_t* out, U v) noexcept {
    for (size_t i = 0; i < sizeof(U); ++i) out[i] = static_cast<uint8_t>(v >> (8u * i));
}
template <typename U>
inline U getUnsigned(const uint8_t* in) noexcept {
    U v = 0;
    for (size_t i = 0; i < sizeof(U); ++i) v = static_cast<U>(v | static_cast<U>(static_cast<U>(in[i]) << (8u * i)));
    return v;
}

inline void put(uint8_t* out, uint8_t v) noexcept { out[0] = v; }
inline void put(uint8_t* out, int8_t v) noexcept { out[0] = static_cast<uint8_t>(v); }
inline void put(uint8_t* out, char v) noexcept { out[0] = static_cast<uint8_t>(v); }
inline void put(uint8_t* out, uint16_t v) noexcept { putUnsigned(out, v); }
inline void put(uint8_t* out, int16_t v) noexcept { putUnsigned(out, static_cast<uint16_t>(v)); }
inline void put(uint8_t* out, uint32_t v) noexcept { putUnsigned(out, v); }
inline void put(uint8_t* out, int32_t v) noexcept { putUnsigned(out, static_cast<uint32_t>(v)); }
inline void put(uint8_t* out, uint64_t v) noexcept { putUnsigned(out, v); }
inline void put(uint8_t* out, int64_t v) noexcept { putUnsigned(out, static_cast<uint64_t>(v)); }
inline void put(uint8_t* out, float v) noexcept {
    uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof(bits));
    putUnsigned(out, bits);
}
inline void put(uint8_t* out, double v) noexcept {
    uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof(bits));
    putUnsigned(out, bits);
}
template <typename T, size_t N>
inline void put(uint8_t* out, const T (&v)[N]) noexcept {
    for (size_t i = 0; i < N; ++i) put(out + i * sizeof(T), v[i]);
}

inline void get(const uint8_t* in, uint8_t& v) noexcept { v = in[0]; }
inline void get(const uint8_t* in, int8_t& v) noexcept { v = static_cast<int8_t>(in[0]); }
inline void get(const uint8_t* in, char& v) noexcept { v = static_cast<char>(in[0]); }
inline void get(const uint8_t* in, uint16_t& v) noexcept { v = getUnsigned<uint16_t>(in); }
inline void get(const uint8_t* in, int16_t& v) noexcept { v = static_cast<int16_t>(getUnsigned<uint16_t>(in)); }
inline void get(const uint8_t* in, uint32_t& v) noexcept { v = getUnsigned<uint32_t>(in); }
inline void get(const uint8_t* in, int32_t& v) noexcept { v = static_cast<int32_t>(getUnsigned<uint32_t>(in)); }
inline void get(const uint8_t* in, uint64_t& v) noexcept { v = getUnsigned<uint64_t>(in); }
inline void get(const uint8_t* in, int64_t& v) noexcept { v = static_cast<int64_t>(getUnsigned<uint64_t>(in)); }
inline void get(const uint8_t* in, float& v) noexcept {
    const uint32_t bits = getUnsigned<uint32_t>(in);
    std::memcpy(&v, &bits, sizeof(v));
}
inline void get(const uint8_t* in, double& v) noexcept {
    const uint64_t bits = getUnsigned<uint64_t>(in);
    std::memcpy(&v, &bits, sizeof(v));
}
template <typename T, size_t N>
inline void get(const uint8_t* in, T (&v)[N]) noexcept {
    for (size_t i = 0; i < N; ++i) get(in + i * sizeof(T), v[i]);
}

}  // namespace wire
}  // namespace mavlink_gen
