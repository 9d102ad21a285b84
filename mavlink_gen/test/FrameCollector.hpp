// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <vector>

#include "mavlink_gen/Parser.hpp"

namespace mavlink_gen {
namespace test {

// A parsed frame copied out of the parser's buffer, so tests can look at it after the callback.
struct CollectedFrame {
    FrameView view;
    std::vector<uint8_t> raw;
    std::vector<uint8_t> payload;
};

class FrameCollector final : public FrameSink {
public:
    void onFrame(const FrameView& frame) noexcept override {
        CollectedFrame c;
        c.view = frame;
        c.raw.assign(frame.raw.begin(), frame.raw.end());
        c.payload.assign(frame.payload.begin(), frame.payload.end());
        c.view.raw = common::ConstByteSpan(nullptr, 0);
        c.view.payload = common::ConstByteSpan(nullptr, 0);
        frames.push_back(std::move(c));
    }
    // Re-points a stored view at its own copies (the vector may have moved them).
    FrameView view(size_t i) const {
        FrameView v = frames[i].view;
        v.raw = common::ConstByteSpan(frames[i].raw.data(), frames[i].raw.size());
        v.payload = common::ConstByteSpan(frames[i].payload.data(), frames[i].payload.size());
        return v;
    }
    std::vector<CollectedFrame> frames;
};

}  // namespace test
}  // namespace mavlink_gen
