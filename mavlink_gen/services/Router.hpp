// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "common/Span.hpp"
#include "mavlink_gen/Frame.hpp"
#include "mavlink_gen/Parser.hpp"

// MAVLink routing between kestrel's links, as mavlink-router does it: every link has its own
// parser; the router learns which (sysid, compid) speaks on which link from verified frames and
// forwards each frame to the other links: broadcasts (target 0 or no target field, unknown ids)
// to all of them, targeted frames only to the links where the target was seen. A frame never goes
// back to the link it came from, and a frame seen again on another link within a short window
// (same sysid, compid, seq, msgid and CRC) is not forwarded a second time, so two links that see
// each other make neither loops nor duplicates. kestrel itself is a local link: frames for it are
// handed to its FrameSink; frames it sends enter through input() on that link.
namespace mavlink_gen::services {

// A byte-stream link's transmit side (serial, UDP, in-memory). false: the frame was not taken.
class LinkOutput {
public:
    virtual bool write(common::ConstByteSpan frame) noexcept = 0;

protected:
    ~LinkOutput() = default;
};

// Sees every frame the router receives, on any link (the .tlog recorder).
class FrameTap {
public:
    virtual void onLinkFrame(size_t link, const FrameView& f, uint64_t now_us, bool duplicate) noexcept = 0;

protected:
    ~FrameTap() = default;
};

struct LinkStats {
    uint32_t rx_frames = 0;     // frames parsed on this link (known and unknown ids)
    uint32_t rx_duplicates = 0; // of those, already seen on another link: not forwarded
    uint32_t rx_unroutable = 0; // targeted at a system no link has shown
    uint32_t tx_frames = 0;     // frames forwarded out of this link
    uint32_t tx_failed = 0;     // the link's write refused them
    uint32_t reentered = 0;     // input() called on this link from inside its own callback: dropped
};

class Router {
public:
    static constexpr size_t kMaxLinks = 4;
    static constexpr size_t kMaxRoutes = 32;
    static constexpr size_t kDedupSlots = 128;  // ~60 ms of a full 921600 baud link
    static constexpr uint64_t kDedupWindowUs = 200000;
    static constexpr int kNoLink = -1;

    // Returns the link index, or kNoLink when kMaxLinks are in use.
    int addLink(LinkOutput& out) noexcept;
    // kestrel's own component: frames for (sysid, compid), and broadcasts, go to sink.
    int addLocal(uint8_t sysid, uint8_t compid, FrameSink& sink) noexcept;
    void setTap(FrameTap* tap) noexcept { m_tap = tap; }

    // Bytes received on a link (for the local link: frames kestrel sends).
    void input(size_t link, common::ConstByteSpan bytes, uint64_t now_us) noexcept;

    size_t linkCount() const noexcept { return m_linkCount; }
    const LinkStats& stats(size_t link) const noexcept { return m_links[link].stats; }
    const Parser& parser(size_t link) const noexcept { return m_links[link].parser; }
    // Bit i set: (sysid, compid) has been seen on link i.
    uint32_t linksOf(uint8_t sysid, uint8_t compid) const noexcept;
    uint32_t routesLost() const noexcept { return m_routesLost; }

private:
    struct Link {
        LinkOutput* out = nullptr;
        FrameSink* local = nullptr;
        Parser parser;
        LinkStats stats;
        bool busy = false;
    };
    struct Route {
        uint8_t sysid = 0;
        uint8_t compid = 0;
        uint32_t links = 0;
    };
    struct Seen {
        uint64_t t_us = 0;
        uint32_t msgid = 0;
        uint16_t crc = 0;
        uint8_t sysid = 0;
        uint8_t compid = 0;
        uint8_t seq = 0;
        uint8_t link = 0;
        bool used = false;
    };
    // Parser callback for one link.
    struct Rx final : FrameSink {
        Router* router = nullptr;
        size_t link = 0;
        uint64_t now_us = 0;
        void onFrame(const FrameView& f) noexcept override { router->route(link, f, now_us); }
    };

    void route(size_t from, const FrameView& f, uint64_t now_us) noexcept;
    bool duplicate(size_t from, const FrameView& f, uint64_t now_us) noexcept;
    void learn(size_t from, uint8_t sysid, uint8_t compid) noexcept;
    uint32_t targets(size_t from, const FrameView& f, bool& unroutable) const noexcept;
    void send(size_t to, const FrameView& f) noexcept;

    Link m_links[kMaxLinks];
    size_t m_linkCount = 0;
    Route m_routes[kMaxRoutes];
    size_t m_routeCount = 0;
    uint32_t m_routesLost = 0;
    Seen m_seen[kDedupSlots];
    size_t m_seenNext = 0;
    FrameTap* m_tap = nullptr;
};

}  // namespace mavlink_gen::services
