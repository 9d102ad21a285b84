// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdio>
#include <cstring>

namespace hal::linux {

// Thread-safe errno text. glibc picks the GNU strerror_r (returns char*) when _GNU_SOURCE is set,
// as g++ always does, and other libcs the XSI one (returns int); the overloads accept either.
inline const char* pickErrorText(const char* gnu_text, const char*) noexcept { return gnu_text; }
inline const char* pickErrorText(int, const char* xsi_buffer) noexcept { return xsi_buffer; }

// Writes "what path: reason" into buf so every backend reports failures the same way.
template <size_t N>
void formatError(char (&buf)[N], const char* what, const char* path, int err) noexcept {
    char tmp[96] = "unknown error";
    const char* reason = pickErrorText(strerror_r(err, tmp, sizeof tmp), tmp);
    std::snprintf(buf, N, "%s %s: %s", what, path != nullptr ? path : "", reason);
}

template <size_t N>
void formatMessage(char (&buf)[N], const char* what, const char* path, const char* reason) noexcept {
    std::snprintf(buf, N, "%s %s: %s", what, path != nullptr ? path : "", reason);
}

}  // namespace hal::linux
