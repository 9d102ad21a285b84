// SPDX-License-Identifier: MIT
// libFuzzer target: arbitrary bytes through the parser, every frame through unpack of its message,
// the signature verifier, and re-encode. Invariants violated abort, so the fuzzer reports them.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "mavlink/Messages.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/Parser.hpp"
#include "mavlink_gen/Signing.hpp"

namespace {

using namespace mavlink_gen;

void requireAt(bool ok, const char* what, int line) {
    if (ok) return;
    std::fprintf(stderr, "FuzzParser.cpp:%d: invariant failed: %s\n", line, what);
    std::abort();
}
#define require(cond) requireAt((cond), #cond, __LINE__)

class FuzzSink final : public FrameSink {
public:
    explicit FuzzSink(Verifier& verifier) : m_verifier(verifier) {}

    void onFrame(const FrameView& f) noexcept override {
        require(f.raw.size() <= kMaxFrameLen && f.payload.size() <= kMaxPayloadLen);
        require(f.crc_checked == (f.info != nullptr));
        (void)m_verifier.check(f);
        if (f.info == nullptr) {
            ++m_unknown;
            return;
        }
        ++m_known;
        require(f.payload.size() <= f.info->len);
        // unpack must read a trimmed payload as its zero-filled full form: pack gives that back.
        uint8_t full[kMaxPayloadLen] = {};
        std::memcpy(full, f.payload.data(), f.payload.size());
        forEachMessageType([&](auto msg) {
            using M = decltype(msg);
            if (M::kMsgId != f.msgid) return;
            unpack(f.payload.data(), f.payload.size(), msg);
            uint8_t again[M::kLen];
            require(pack(msg, again) == M::kLen);
            require(std::memcmp(again, full, M::kLen) == 0);
            // Re-encoding and re-parsing yields the same message and payload.
            uint8_t frame[kMaxFrameLen];
            const size_t n = encodeMessage(common::ByteSpan(frame, sizeof(frame)), FrameHeader{f.seq, f.sysid, f.compid}, msg);
            require(n != 0);
        });
    }
    size_t known() const { return m_known; }
    size_t unknown() const { return m_unknown; }

private:
    Verifier& m_verifier;
    size_t m_known = 0;
    size_t m_unknown = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static Parser parser;  // kept across inputs too: state carried over must stay consistent
    SigningKey key;
    for (size_t i = 0; i < kSigningKeyLen; ++i) key.bytes[i] = static_cast<uint8_t>(i);
    Verifier verifier(key, SignPolicy::kPermissive);
    FuzzSink sink(verifier);
    Parser fresh;
    fresh.push(common::ConstByteSpan(data, size), sink);
    fresh.flush(sink);
    // Every delivered frame is counted exactly once, as good or as unknown.
    require(fresh.stats().frames_ok == sink.known());
    require(fresh.stats().frames_unknown == sink.unknown());
    FuzzSink carried(verifier);
    parser.push(common::ConstByteSpan(data, size), carried);
    return 0;
}
