// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <vector>

#include "mavlink/Messages.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/Parser.hpp"
#include "mavlink_gen/services/CommandClient.hpp"

namespace services_test {

// Delivers a message from (sysid, compid) through the real encoder and parser, so services see
// exactly the FrameView a link would give them.
template <typename M, typename Handler>
void deliver(const M& msg, uint8_t sysid, uint8_t compid, Handler&& handler) {
    struct Sink : mavlink_gen::FrameSink {
        Handler& h;
        explicit Sink(Handler& hh) : h(hh) {}
        void onFrame(const mavlink_gen::FrameView& f) noexcept override { h(f); }
    } sink{handler};
    uint8_t buf[mavlink_gen::kMaxFrameLen];
    mavlink_gen::Framer framer(sysid, compid);
    const size_t n = framer.write(common::ByteSpan(buf, sizeof buf), msg);
    mavlink_gen::Parser parser;
    parser.push(common::ConstByteSpan(buf, n), sink);
}

// Records every COMMAND_LONG the client transmits.
struct RecordingTransport : mavlink_gen::services::CommandTransport {
    std::vector<mavlink_gen::CommandLong> sent;
    void sendCommand(const mavlink_gen::CommandLong& c) noexcept override { sent.push_back(c); }
};

}  // namespace services_test
