// SPDX-License-Identifier: MIT
#pragma once
#include <vector>

#include "mavlink/Messages.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/Parser.hpp"
#include "mavlink_gen/services/Messages.hpp"
#include "sim/vehicle/Px4Vehicle.hpp"

namespace sim_test {

// A ground-station-side peer of the simulated vehicle: sends messages through the real codec
// and keeps every frame the vehicle sends back, decoded on demand.
class VehicleRig : public mavlink_gen::FrameSink {
public:
    explicit VehicleRig(const sim::Px4VehicleConfig& cfg = {}) : vehicle(cfg), framer(245, 190) {
        vehicle.addLink([this](const uint8_t* b, size_t n) { parser.push(common::ConstByteSpan(b, n), *this); });
    }
    template <typename M>
    void send(const M& msg) {
        uint8_t buf[mavlink_gen::kMaxFrameLen];
        const size_t n = framer.write(common::ByteSpan(buf, sizeof buf), msg);
        vehicle.receive(0, buf, n);
    }
    void onFrame(const mavlink_gen::FrameView& f) noexcept override {
        Rx rx;
        rx.msgid = f.msgid;
        rx.t_us = vehicle.nowUs();
        rx.payload.assign(f.payload.begin(), f.payload.end());
        frames.push_back(rx);
    }
    template <typename M>
    std::vector<M> all() const {
        std::vector<M> out;
        for (const Rx& r : frames) {
            if (r.msgid != M::kMsgId) continue;
            M m;
            unpack(r.payload.data(), r.payload.size(), m);
            out.push_back(m);
        }
        return out;
    }
    template <typename M>
    bool last(M& out) const {
        const auto v = all<M>();
        if (v.empty()) return false;
        out = v.back();
        return true;
    }
    size_t count(uint32_t msgid, uint64_t from_us = 0) const {
        size_t n = 0;
        for (const Rx& r : frames) n += (r.msgid == msgid && r.t_us >= from_us) ? 1 : 0;
        return n;
    }
    void run(double seconds) { vehicle.advanceTo(vehicle.nowUs() + static_cast<uint64_t>(seconds * 1e6)); }
    mavlink_gen::CommandAck commandAndAck(uint16_t command, float p1 = 0, float p2 = 0, float p3 = 0, float p7 = 0) {
        frames.clear();
        mavlink_gen::CommandLong c;
        c.target_system = 1;
        c.target_component = 1;
        c.command = command;
        c.param1 = p1;
        c.param2 = p2;
        c.param3 = p3;
        c.param7 = p7;
        send(c);
        mavlink_gen::CommandAck ack;
        ack.result = 255;
        last(ack);
        return ack;
    }
    // A proof-of-life stream at 20 Hz for `seconds`, ending with a setpoint: 0.2 s spans at
    // least one of commander's 10 Hz health checks, which a request for Offboard is judged on.
    void stream(float vn, float ve, float vd, float yaw, double seconds = 0.2) {
        for (double t = 0.0; t < seconds; t += 0.05) {
            velocitySetpoint(vn, ve, vd, yaw);
            run(0.05);
        }
        velocitySetpoint(vn, ve, vd, yaw);
    }
    void velocitySetpoint(float vn, float ve, float vd, float yaw, uint8_t frame = 1, uint16_t mask = 0x09C7) {
        // kestrel's own setpoint message, then the frame and mask under test.
        mavlink_gen::SetPositionTargetLocalNed s = mavlink_gen::services::velocitySetpoint(0, vn, ve, vd, yaw, 1, 1);
        s.coordinate_frame = frame;
        s.type_mask = mask;
        send(s);
    }

    struct Rx {
        uint32_t msgid;
        uint64_t t_us;
        std::vector<uint8_t> payload;
    };
    sim::Px4Vehicle vehicle;
    mavlink_gen::Framer framer;
    mavlink_gen::Parser parser;
    std::vector<Rx> frames;
};

}  // namespace sim_test
