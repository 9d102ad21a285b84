// SPDX-License-Identifier: MIT
// mavlink-bench: static footprint of the codec objects and host throughput of parse, encode, sign
// and verify, so the Pi budget can be checked against numbers rather than guesses.
#include <chrono>
#include <cstdio>
#include <vector>

#include "mavlink/Messages.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/Parser.hpp"
#include "mavlink_gen/Signing.hpp"

using namespace mavlink_gen;

namespace {

constexpr int kFrames = 100000;

struct CountingSink final : FrameSink {
    size_t frames = 0;
    Verifier* verifier = nullptr;
    size_t accepted = 0;
    void onFrame(const FrameView& f) noexcept override {
        ++frames;
        if (verifier != nullptr && verifier->check(f) == Verdict::kAcceptedSigned) ++accepted;
    }
};

double secondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<uint8_t> setpointStream(Signer* signer) {
    SetPositionTargetLocalNed sp;
    sp.time_boot_ms = 1000;
    sp.vx = 1.0f;
    sp.type_mask = 0x09C7;
    sp.coordinate_frame = 1;
    std::vector<uint8_t> s;
    uint8_t buf[kMaxFrameLen];
    for (int i = 0; i < kFrames; ++i) {
        const size_t n = encodeMessage(common::ByteSpan(buf, sizeof(buf)), FrameHeader{static_cast<uint8_t>(i), 245, 190}, sp, signer);
        s.insert(s.end(), buf, buf + n);
    }
    return s;
}

void parse(const char* what, const std::vector<uint8_t>& s, Verifier* verifier) {
    Parser parser;
    CountingSink sink;
    sink.verifier = verifier;
    const auto t0 = std::chrono::steady_clock::now();
    parser.push(common::ConstByteSpan(s.data(), s.size()), sink);
    const double sec = secondsSince(t0);
    std::printf("%-28s %6zu frames %8zu bytes  %7.3f us/frame  %6.1f MB/s\n", what, sink.frames, s.size(),
                sec / static_cast<double>(sink.frames) * 1e6, static_cast<double>(s.size()) / sec / 1e6);
}

}  // namespace

int main() {
    std::printf("sizeof Parser %zu B, Verifier %zu B, Signer %zu B, Framer %zu B\n", sizeof(Parser), sizeof(Verifier),
                sizeof(Signer), sizeof(Framer));
    SigningKey key;
    for (size_t i = 0; i < kSigningKeyLen; ++i) key.bytes[i] = static_cast<uint8_t>(i);

    auto t0 = std::chrono::steady_clock::now();
    const std::vector<uint8_t> plain = setpointStream(nullptr);
    std::printf("%-28s %7.3f us/frame\n", "encode SET_POSITION_TARGET", secondsSince(t0) / kFrames * 1e6);
    Signer signer(key, 0);
    signer.setTime(1000000u);
    t0 = std::chrono::steady_clock::now();
    const std::vector<uint8_t> signedStream = setpointStream(&signer);
    std::printf("%-28s %7.3f us/frame\n", "encode + sign", secondsSince(t0) / kFrames * 1e6);

    parse("parse unsigned", plain, nullptr);
    Verifier verifier(key, SignPolicy::kRequireSigned);
    verifier.setTime(1000000u);
    parse("parse + verify signed", signedStream, &verifier);
    return verifier.stats().accepted_signed == static_cast<uint32_t>(kFrames) ? 0 : 1;
}
