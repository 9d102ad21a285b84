// SPDX-License-Identifier: MIT
#include "hal/params/ParamSaveStatic.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace hal::params {
namespace {

using mavlink_gen::services::ParamServer;
using mavlink_gen::services::ParamType;

constexpr size_t kTextBytes = 48 * 1024;  // 256 rows of up to ~100 characters and the header
constexpr size_t kPathBytes = 512;

struct Text {
    char buf[kTextBytes];
    size_t len = 0;
    bool overflow = false;
    // printf-checked (the attribute), which a template forwarding its format could not be.
    __attribute__((format(printf, 2, 3))) void add(const char* fmt, ...) noexcept {
        if (overflow) return;
        va_list args;
        va_start(args, fmt);
        const int n = std::vsnprintf(buf + len, kTextBytes - len, fmt, args);
        va_end(args);
        if (n < 0 || static_cast<size_t>(n) >= kTextBytes - len) overflow = true;
        else len += static_cast<size_t>(n);
    }
};

bool fail(char* error, size_t error_len, const char* what, const char* path) noexcept {
    std::snprintf(error, error_len, "%s: %s (%s unchanged)", what, std::strerror(errno), path);
    return false;
}

}  // namespace

bool saveParamFileStatic(const char* path, const ParamServer& server, char* error, size_t error_len) noexcept {
    static Text text;  // static: a 48 KiB frame would not fit a small thread stack
    static size_t order[ParamServer::kMaxParams];
    text.len = 0;
    text.overflow = false;
    text.add("# Onboard parameters for Vehicle %u\n#\n# Stack: kestrel\n# Vehicle: Onboard computer\n",
             static_cast<unsigned>(server.sysid()));
    text.add("#\n# Vehicle-Id Component-Id Name Value Type\n");
    const size_t n = server.count();
    for (size_t i = 0; i < n; ++i) order[i] = i;
    for (size_t i = 1; i < n; ++i) {  // insertion sort by name, as QGroundControl orders rows
        const size_t v = order[i];
        size_t j = i;
        while (j > 0 && std::strcmp(server.desc(order[j - 1]).name, server.desc(v).name) > 0) {
            order[j] = order[j - 1];
            --j;
        }
        order[j] = v;
    }
    for (size_t k = 0; k < n; ++k) {
        const size_t i = order[k];
        text.add("%u\t%u\t%s\t", static_cast<unsigned>(server.sysid()), static_cast<unsigned>(server.compid()),
                 server.desc(i).name);
        if (server.desc(i).type == ParamType::kReal32) text.add("%.9g", server.value(i));
        else text.add("%lld", static_cast<long long>(server.value(i)));
        text.add("\t%d\n", static_cast<int>(server.desc(i).type));
    }
    if (text.overflow) {
        std::snprintf(error, error_len, "parameter text larger than %zu bytes (%s unchanged)", kTextBytes, path);
        return false;
    }
    char tmp[kPathBytes];
    if (std::snprintf(tmp, sizeof tmp, "%s.tmpXXXXXX", path) >= static_cast<int>(sizeof tmp)) {
        std::snprintf(error, error_len, "path too long: %s", path);
        return false;
    }
    struct stat old {};
    const mode_t mode = ::stat(path, &old) == 0 ? (old.st_mode & 07777) : 0644;
    const int fd = ::mkstemp(tmp);
    if (fd < 0) return fail(error, error_len, "cannot create a temporary file", path);
    size_t done = 0;
    bool ok = true;
    while (done < text.len) {
        const ssize_t w = ::write(fd, text.buf + done, text.len - done);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) {
            ok = false;
            break;
        }
        done += static_cast<size_t>(w);
    }
    ok = ok && ::fchmod(fd, mode) == 0 && ::fsync(fd) == 0;
    ok = (::close(fd) == 0) && ok;
    if (!ok || ::rename(tmp, path) != 0) {
        const int saved = errno;
        ::unlink(tmp);
        errno = saved;
        return fail(error, error_len, "write failed", path);
    }
    char dir[kPathBytes];
    std::snprintf(dir, sizeof dir, "%s", path);
    char* slash = std::strrchr(dir, '/');
    if (slash == nullptr) std::snprintf(dir, sizeof dir, ".");
    else if (slash == dir) slash[1] = '\0';
    else *slash = '\0';
    const int dfd = ::open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dfd >= 0) {
        (void)::fsync(dfd);
        ::close(dfd);
    }
    return true;
}

}  // namespace hal::params
