// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

#include "firmware/detect/DetectionDatagram.hpp"
#include "hal/SerialPort.hpp"
#include "hal/UdpSocket.hpp"
#include "mavlink/Messages.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/Parser.hpp"

namespace no_heap {

// An allocation-free stand-in for PX4 and for an external detector, so that the no-heap proof
// can drive every task of the App for real: telemetry and heartbeats out, DO_SET_MODE acked
// and obeyed, and a target that comes and goes in front of the camera.
class ScriptedAutopilot final : private mavlink_gen::FrameSink {
public:
    void step(uint64_t now_us, hal::SerialPort& link, hal::UdpSocket& detections) {
        uint8_t rx[512];
        size_t n = 0;
        while (link.read(common::ByteSpan(rx), n) == common::Status::kOk && n > 0) {
            m_parser.push(common::ConstByteSpan(rx, n), *this);
        }
        m_now_us = now_us;
        if (m_haveAck) {
            send(m_ack, link);
            m_haveAck = false;
        }
        const uint32_t ms = static_cast<uint32_t>(now_us / 1000);
        if (now_us >= m_nextHeartbeat_us) {
            m_nextHeartbeat_us = now_us + 1000000;
            mavlink_gen::Heartbeat hb;
            hb.type = 2;
            hb.autopilot = 12;
            hb.base_mode = 157;
            hb.custom_mode = m_customMode;
            hb.system_status = 4;
            send(hb, link);
        }
        mavlink_gen::Attitude att;
        att.time_boot_ms = ms;
        send(att, link);
        mavlink_gen::LocalPositionNed lp;
        lp.time_boot_ms = ms;
        lp.x = static_cast<float>(now_us % 100000000) * 1e-6f;
        lp.z = -20.0f;
        lp.vx = 1.0f;
        send(lp, link);
        mavlink_gen::ExtendedSysState ext;
        ext.landed_state = 2;
        send(ext, link);
        // A ground station on the same link: lists kestrel's parameters, then changes one.
        if (!m_listed && now_us >= 20000000) {
            m_listed = true;
            mavlink_gen::ParamRequestList req;
            req.target_system = 1;
            req.target_component = 191;
            send(req, link);
        }
        if (!m_set && now_us >= 30000000) {
            m_set = true;
            mavlink_gen::ParamSet set;
            set.target_system = 1;
            set.target_component = 191;
            const char id[] = "K1";
            for (size_t i = 0; i < sizeof id; ++i) set.param_id[i] = id[i];
            set.param_value = 2.0f;
            set.param_type = 9;
            send(set, link);
        }
        // Detections at 10 Hz: a target for 6 s of every 12 s, closing in from 30 m.
        if (now_us >= m_nextDetection_us) {
            m_nextDetection_us = now_us + 100000;
            fw::DetectionFrame f;
            f.sequence = ++m_detSeq;
            const uint64_t phase_us = now_us % 12000000;
            if (phase_us < 6000000) {
                const float half = 0.006f + 0.004f * static_cast<float>(phase_us) * 1e-6f;
                f.count = 1;
                f.boxes[0] = {1, 0.92f, 0.5f - half, 0.5f - half, 0.5f + half, 0.5f + half};
            }
            char text[256];
            const size_t len = fw::formatDetectionDatagram(f, 640, 480, text, sizeof text);
            (void)detections.send(common::ConstByteSpan(reinterpret_cast<const uint8_t*>(text), len));
        }
    }
    uint32_t modeCommands() const { return m_modeCommands; }
    uint32_t setpoints() const { return m_setpoints; }
    uint32_t paramValues() const { return m_paramValues; }

private:
    template <typename M>
    void send(const M& msg, hal::SerialPort& link) {
        uint8_t buf[mavlink_gen::kMaxFrameLen];
        const size_t n = m_framer.write(common::ByteSpan(buf, sizeof buf), msg);
        size_t written = 0;
        (void)link.write(common::ConstByteSpan(buf, n), written);
    }
    void onFrame(const mavlink_gen::FrameView& f) noexcept override {
        if (f.msgid == mavlink_gen::SetPositionTargetLocalNed::kMsgId) ++m_setpoints;
        if (f.msgid == mavlink_gen::ParamValue::kMsgId) ++m_paramValues;
        if (f.msgid != mavlink_gen::CommandLong::kMsgId) return;
        mavlink_gen::CommandLong c;
        unpack(f.payload.data(), f.payload.size(), c);
        ++m_modeCommands;
        m_customMode = (static_cast<uint32_t>(c.param2) << 16) | (static_cast<uint32_t>(c.param3) << 24);
        mavlink_gen::CommandAck ack;
        ack.command = c.command;
        ack.result = 0;
        ack.target_system = f.sysid;
        ack.target_component = f.compid;
        m_ack = ack;
        m_haveAck = true;
        m_nextHeartbeat_us = m_now_us;  // the new mode shows at once
    }

    mavlink_gen::Framer m_framer{1, 1};
    mavlink_gen::Parser m_parser;
    uint64_t m_now_us = 0;
    uint64_t m_nextHeartbeat_us = 0;
    uint64_t m_nextDetection_us = 0;
    uint32_t m_customMode = 0x04040000;  // AUTO.MISSION
    uint32_t m_detSeq = 0;
    uint32_t m_modeCommands = 0;
    uint32_t m_setpoints = 0;
    uint32_t m_paramValues = 0;
    bool m_listed = false;
    bool m_set = false;
    mavlink_gen::CommandAck m_ack;
    bool m_haveAck = false;
};

}  // namespace no_heap
