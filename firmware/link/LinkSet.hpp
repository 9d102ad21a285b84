// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>
#include <cstdint>

#include "firmware/link/FrameQueue.hpp"
#include "hal/SerialPort.hpp"
#include "mavlink_gen/services/Router.hpp"

namespace fw {

// kestrel's MAVLink links — the autopilot and, optionally, a ground station — with a router
// between them (mavlink-router style) and kestrel itself as the router's local endpoint. Each
// byte link has a transmit queue the router fills with whole frames; mav_tx drains them.
class LinkSet {
public:
    static constexpr size_t kMaxByteLinks = 2;
    enum : size_t { kAutopilot = 0, kGroundStation = 1 };

    LinkSet(hal::SerialPort& autopilot, hal::SerialPort* ground_station) noexcept;
    // Registers the links and kestrel (sysid, compid) with the router; frames for kestrel, and
    // broadcasts, go to `local`.
    bool bind(uint8_t sysid, uint8_t compid, mavlink_gen::FrameSink& local) noexcept;

    size_t byteLinks() const noexcept { return m_count; }
    hal::SerialPort& port(size_t i) noexcept { return *m_ports[i]; }
    FrameQueue& txQueue(size_t i) noexcept { return m_tx[i]; }
    const FrameQueue& txQueue(size_t i) const noexcept { return m_tx[i]; }
    size_t routerLink(size_t i) const noexcept { return static_cast<size_t>(m_routerIndex[i]); }
    size_t localLink() const noexcept { return static_cast<size_t>(m_local); }
    mavlink_gen::services::Router& router() noexcept { return m_router; }
    const mavlink_gen::services::Router& router() const noexcept { return m_router; }

    // What kestrel sends enters the router on its local link through this port.
    class LocalPort final : public hal::SerialPort {
    public:
        explicit LocalPort(LinkSet& links) noexcept : m_links(links) {}
        void setTime(uint64_t now_us) noexcept { m_now_us = now_us; }
        common::Status read(common::ByteSpan, size_t& n) noexcept override {
            n = 0;
            return common::Status::kWouldBlock;
        }
        common::Status write(common::ConstByteSpan src, size_t& n) noexcept override {
            m_links.m_router.input(m_links.localLink(), src, m_now_us);
            n = src.size();
            return common::Status::kOk;
        }

    private:
        LinkSet& m_links;
        uint64_t m_now_us = 0;
    };
    LocalPort& localPort() noexcept { return m_localPort; }

private:
    hal::SerialPort* m_ports[kMaxByteLinks] = {};
    FrameQueue m_tx[kMaxByteLinks];
    int m_routerIndex[kMaxByteLinks] = {-1, -1};
    size_t m_count = 0;
    int m_local = -1;
    mavlink_gen::services::Router m_router;
    LocalPort m_localPort{*this};
};

}  // namespace fw
