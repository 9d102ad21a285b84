// SPDX-License-Identifier: MIT
#include "hal/sim/RingFile.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>

namespace hal::sim {

using common::Status;

Status RingFilePublisher::open(const char* path, uint32_t slot_count, uint32_t max_payload) noexcept {
    close();
    if (path == nullptr || std::strlen(path) + 8 >= sizeof m_path) {
        std::snprintf(m_error, sizeof m_error, "ring path missing or too long");
        return Status::kInvalid;
    }
    const size_t bytes = ring::bytesFor(slot_count, max_payload);
    char tmp[sizeof m_path + 8];
    std::snprintf(tmp, sizeof tmp, "%s.tmp", path);
    const int fd = ::open(tmp, O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        std::snprintf(m_error, sizeof m_error, "cannot create %s: %s", tmp, std::strerror(errno));
        return Status::kNotOpen;
    }
    void* p = MAP_FAILED;
    if (::ftruncate(fd, static_cast<off_t>(bytes)) == 0) p = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
    const int err = errno;
    ::close(fd);
    if (p == MAP_FAILED) {
        std::snprintf(m_error, sizeof m_error, "cannot map %zu bytes of %s: %s", bytes, tmp, std::strerror(err));
        ::unlink(tmp);
        return Status::kNotOpen;
    }
    // A new id per publisher, so a reader that finds a restarted one numbers from 1 again.
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    const uint32_t id = static_cast<uint32_t>(::getpid()) * 2654435761u ^ static_cast<uint32_t>(ts.tv_nsec) ^ 1u;
    m_map = static_cast<uint8_t*>(p);
    m_bytes = bytes;
    if (m_writer.init(common::ByteSpan(m_map, bytes), slot_count, max_payload, id) != Status::kOk ||
        ::rename(tmp, path) != 0) {
        std::snprintf(m_error, sizeof m_error, "cannot set up the ring at %s: %s", path, std::strerror(errno));
        ::munmap(m_map, m_bytes);
        m_map = nullptr;
        ::unlink(tmp);
        return Status::kInvalid;
    }
    std::snprintf(m_path, sizeof m_path, "%s", path);
    return Status::kOk;
}

void RingFilePublisher::close() noexcept {
    if (m_map == nullptr) return;
    m_writer.close();
    ::munmap(m_map, m_bytes);
    m_map = nullptr;
    ::unlink(m_path);
}

Status RingFileSource::map(const uint8_t*& ring, size_t& bytes) noexcept {
    unmap();
    const int fd = ::open(m_path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) return Status::kNotOpen;
    struct stat st {};
    void* p = MAP_FAILED;
    if (::fstat(fd, &st) == 0 && st.st_size >= static_cast<off_t>(ring::kFileHeaderBytes)) {
        p = ::mmap(nullptr, static_cast<size_t>(st.st_size), PROT_READ, MAP_SHARED, fd, 0);
    }
    ::close(fd);  // the mapping keeps the file
    if (p == MAP_FAILED) return Status::kNotOpen;
    m_map = static_cast<const uint8_t*>(p);
    m_bytes = static_cast<size_t>(st.st_size);
    ring = m_map;
    bytes = m_bytes;
    return Status::kOk;
}

void RingFileSource::unmap() noexcept {
    if (m_map == nullptr) return;
    ::munmap(const_cast<uint8_t*>(m_map), m_bytes);
    m_map = nullptr;
}

}  // namespace hal::sim
