// SPDX-License-Identifier: MIT
#include "mavlink_gen/services/Router.hpp"

#include <cstring>

namespace mavlink_gen::services {
namespace {
// Payload offset of a named uint8 field, or -1 when the message has none.
int fieldOffset(const MessageInfo* info, const char* name) noexcept {
    if (info == nullptr) return -1;
    for (uint8_t i = 0; i < info->field_count; ++i) {
        if (std::strcmp(info->fields[i].name, name) == 0) return info->fields[i].offset;
    }
    return -1;
}

// A trimmed v2 payload drops trailing zeros, so a field past its end is zero.
uint8_t payloadByte(const FrameView& f, int offset) noexcept {
    if (offset < 0 || static_cast<size_t>(offset) >= f.payload.size()) return 0;
    return f.payload[static_cast<size_t>(offset)];
}

uint16_t frameCrc(const FrameView& f) noexcept {
    const size_t at = f.raw.size() - kChecksumLen - (f.is_signed ? kSignatureLen : 0);
    return static_cast<uint16_t>(f.raw[at] | (f.raw[at + 1] << 8));
}
}  // namespace

int Router::addLink(LinkOutput& out) noexcept {
    if (m_linkCount >= kMaxLinks) return kNoLink;
    m_links[m_linkCount].out = &out;
    return static_cast<int>(m_linkCount++);
}

int Router::addLocal(uint8_t sysid, uint8_t compid, FrameSink& sink) noexcept {
    if (m_linkCount >= kMaxLinks) return kNoLink;
    m_links[m_linkCount].local = &sink;
    learn(m_linkCount, sysid, compid);
    return static_cast<int>(m_linkCount++);
}

void Router::input(size_t link, common::ConstByteSpan bytes, uint64_t now_us) noexcept {
    if (link >= m_linkCount) return;
    Link& l = m_links[link];
    if (l.busy) {
        // The parser is mid-frame in a callback further up the stack: feeding it would corrupt it.
        ++l.stats.reentered;
        return;
    }
    l.busy = true;
    Rx rx;
    rx.router = this;
    rx.link = link;
    rx.now_us = now_us;
    l.parser.push(bytes, rx);
    l.busy = false;
}

uint32_t Router::linksOf(uint8_t sysid, uint8_t compid) const noexcept {
    for (size_t i = 0; i < m_routeCount; ++i) {
        if (m_routes[i].sysid == sysid && m_routes[i].compid == compid) return m_routes[i].links;
    }
    return 0;
}

void Router::learn(size_t from, uint8_t sysid, uint8_t compid) noexcept {
    const uint32_t bit = 1u << from;
    for (size_t i = 0; i < m_routeCount; ++i) {
        if (m_routes[i].sysid == sysid && m_routes[i].compid == compid) {
            m_routes[i].links |= bit;
            return;
        }
    }
    if (m_routeCount >= kMaxRoutes) {
        ++m_routesLost;  // unknown targets beyond the table are dropped, as unroutable
        return;
    }
    m_routes[m_routeCount++] = Route{sysid, compid, bit};
}

bool Router::duplicate(size_t from, const FrameView& f, uint64_t now_us) noexcept {
    const uint16_t crc = frameCrc(f);
    for (const Seen& s : m_seen) {
        if (!s.used || now_us - s.t_us > kDedupWindowUs) continue;
        if (s.msgid == f.msgid && s.crc == crc && s.sysid == f.sysid && s.compid == f.compid && s.seq == f.seq &&
            s.link != from) {
            return true;
        }
    }
    Seen& slot = m_seen[m_seenNext];
    m_seenNext = (m_seenNext + 1) % kDedupSlots;
    slot = Seen{now_us, f.msgid, crc, f.sysid, f.compid, f.seq, static_cast<uint8_t>(from), true};
    return false;
}

uint32_t Router::targets(size_t from, const FrameView& f, bool& unroutable) const noexcept {
    unroutable = false;
    const uint32_t all = (1u << m_linkCount) - 1u;
    const uint32_t others = all & ~(1u << from);
    // Unknown ids (no field table) and messages without a target go everywhere.
    const int sys_at = f.crc_checked ? fieldOffset(f.info, "target_system") : -1;
    if (sys_at < 0) return others;
    const uint8_t target_sys = payloadByte(f, sys_at);
    if (target_sys == 0) return others;
    const uint8_t target_comp = payloadByte(f, fieldOffset(f.info, "target_component"));
    uint32_t exact = 0;
    uint32_t system = 0;
    for (size_t i = 0; i < m_routeCount; ++i) {
        if (m_routes[i].sysid != target_sys) continue;
        system |= m_routes[i].links;
        if (target_comp == 0 || m_routes[i].compid == target_comp) exact |= m_routes[i].links;
    }
    if (exact == 0) {
        // A component that has not spoken yet may sit behind its system's links; the local link
        // is only kestrel's own component, so it gets nothing on this guess.
        for (size_t i = 0; i < m_linkCount; ++i) {
            if (m_links[i].local != nullptr) system &= ~(1u << i);
        }
        exact = system;
    }
    if (exact == 0) unroutable = true;
    return exact & others;
}

void Router::route(size_t from, const FrameView& f, uint64_t now_us) noexcept {
    Link& src = m_links[from];
    ++src.stats.rx_frames;
    const bool dup = duplicate(from, f, now_us);
    if (m_tap != nullptr) m_tap->onLinkFrame(from, f, now_us, dup);
    if (dup) {
        ++src.stats.rx_duplicates;
        return;
    }
    // Only verified frames teach routes: an unknown id's CRC could not be checked.
    if (f.crc_checked && f.sysid != 0) learn(from, f.sysid, f.compid);
    bool unroutable = false;
    const uint32_t mask = targets(from, f, unroutable);
    if (unroutable) ++src.stats.rx_unroutable;
    for (size_t i = 0; i < m_linkCount; ++i) {
        if ((mask & (1u << i)) != 0) send(i, f);
    }
}

void Router::send(size_t to, const FrameView& f) noexcept {
    Link& l = m_links[to];
    ++l.stats.tx_frames;
    if (l.local != nullptr) {
        l.local->onFrame(f);
        return;
    }
    if (!l.out->write(f.raw)) ++l.stats.tx_failed;
}

}  // namespace mavlink_gen::services
