// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Status.hpp"
#include "hal/sim/FrameRing.hpp"
#include "hal/sim/SimCamera.hpp"

namespace hal::sim {

// The simulator's frame ring in a shared file (POSIX; /dev/shm keeps it in memory), so a
// separate kestrel reads kestrel-sim's rendered frames: docs/icd-sim-camera.md.
constexpr const char* kDefaultRingPath = "/dev/shm/kestrel-camera";

// The publisher's side: creates the ring under a temporary name and renames it into place, so
// a reader never maps a half-made ring; a publisher restarting replaces the file (readers of
// the old one see it go stale and re-open). close() marks the ring closed and removes it.
class RingFilePublisher {
public:
    RingFilePublisher() noexcept = default;
    RingFilePublisher(const RingFilePublisher&) = delete;
    RingFilePublisher& operator=(const RingFilePublisher&) = delete;
    ~RingFilePublisher() { close(); }

    [[nodiscard]] common::Status open(const char* path, uint32_t slot_count, uint32_t max_payload) noexcept;
    // kNotOpen before open() and after close(): the writer's memory is unmapped then.
    [[nodiscard]] common::Status publish(const Image& image, uint64_t timestamp_us) noexcept {
        if (m_map == nullptr) return common::Status::kNotOpen;
        return m_writer.publish(image, timestamp_us);
    }
    void close() noexcept;
    const char* lastError() const noexcept { return m_error; }
    uint32_t published() const noexcept { return m_writer.published(); }

private:
    FrameRingWriter m_writer;
    uint8_t* m_map = nullptr;
    size_t m_bytes = 0;
    char m_path[256] = "";
    char m_error[640] = "";
};

// The reader's side, a RingSource for SimCamera: maps the file read-only when it exists.
class RingFileSource final : public RingSource {
public:
    explicit RingFileSource(const char* path) noexcept : m_path(path) {}
    RingFileSource(const RingFileSource&) = delete;
    RingFileSource& operator=(const RingFileSource&) = delete;
    ~RingFileSource() { unmap(); }

    common::Status map(const uint8_t*& ring, size_t& bytes) noexcept override;
    void unmap() noexcept override;
    const char* path() const noexcept { return m_path; }

private:
    const char* m_path;
    const uint8_t* m_map = nullptr;
    size_t m_bytes = 0;
};

}  // namespace hal::sim
