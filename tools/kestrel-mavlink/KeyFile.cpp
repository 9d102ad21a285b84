// SPDX-License-Identifier: MIT
#include "tools/kestrel-mavlink/KeyFile.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace kestrel_mavlink {
namespace {

KeyFileResult refuse(common::Status status, const char* path, const char* why) noexcept {
    KeyFileResult r;
    r.status = status;
    std::snprintf(r.message, sizeof(r.message), "key file %s: %s", path, why);
    return r;
}

}  // namespace

KeyFileResult loadKeyFile(const char* path, uint8_t (&key)[kKeyFileLen]) noexcept {
    // open, then fstat the descriptor: the checks apply to the very file that is read.
    const int fd = ::open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        return refuse(errno == ENOENT ? common::Status::kNotOpen : common::Status::kIoError, path, std::strerror(errno));
    }
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        const int e = errno;
        ::close(fd);
        return refuse(common::Status::kIoError, path, std::strerror(e));
    }
    if (!S_ISREG(st.st_mode)) {
        ::close(fd);
        return refuse(common::Status::kInvalid, path, "not a regular file");
    }
    const unsigned mode = static_cast<unsigned>(st.st_mode) & 07777u;
    if ((mode & ~0600u) != 0) {
        ::close(fd);
        char why[120];
        std::snprintf(why, sizeof(why), "permissions %04o are wider than 0600 (run: chmod 600 %s)", mode, path);
        return refuse(common::Status::kInvalid, path, why);
    }
    if (st.st_size != static_cast<off_t>(kKeyFileLen)) {
        ::close(fd);
        char why[80];
        std::snprintf(why, sizeof(why), "is %lld bytes, a signing key is exactly 32", static_cast<long long>(st.st_size));
        return refuse(common::Status::kInvalid, path, why);
    }
    size_t got = 0;
    while (got < kKeyFileLen) {
        const ssize_t n = ::read(fd, key + got, kKeyFileLen - got);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int e = n < 0 ? errno : EIO;
            ::close(fd);
            return refuse(common::Status::kIoError, path, std::strerror(e));
        }
        got += static_cast<size_t>(n);
    }
    ::close(fd);
    KeyFileResult ok;
    ok.status = common::Status::kOk;
    return ok;
}

}  // namespace kestrel_mavlink
