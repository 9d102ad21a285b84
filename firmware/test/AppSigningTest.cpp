// SPDX-License-Identifier: MIT
// MAVLink 2 signing in the App: what kestrel sends is signed with its key, and with signing
// required, frames for kestrel that are unsigned or signed with another key are refused.
#include <cstring>
#include <memory>
#include <vector>

#include "firmware/App.hpp"
#include "hal/fake/BytePipe.hpp"
#include "hal/fake/PatternCamera.hpp"
#include "hal/fake/SteppedClock.hpp"
#include "mavlink/Messages.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/Parser.hpp"
#include "mavlink_gen/Signing.hpp"
// CppUTest last: its leak-detector macros must not see the standard headers.
#include "CppUTest/TestHarness.h"

namespace {

mavlink_gen::SigningKey keyOf(uint8_t seed) {
    mavlink_gen::SigningKey k;
    for (size_t i = 0; i < sizeof k.bytes; ++i) k.bytes[i] = static_cast<uint8_t>(seed + 7 * i);
    return k;
}
constexpr int64_t kUnixAtBoot_us = 1765000000LL * 1000000;  // Dec 2025

struct Peer : mavlink_gen::FrameSink {
    explicit Peer(const mavlink_gen::SigningKey& k) : verifier(k, mavlink_gen::SignPolicy::kRequireSigned) {
        verifier.setTime(mavlink_gen::signingTimestampFromUnixUs(kUnixAtBoot_us));
    }
    mavlink_gen::Parser parser;
    mavlink_gen::Verifier verifier;
    uint32_t frames = 0, verified = 0, param_values = 0;
    void onFrame(const mavlink_gen::FrameView& f) noexcept override {
        ++frames;
        const auto v = verifier.check(f);
        if (v == mavlink_gen::Verdict::kAcceptedSigned) ++verified;
        if (f.msgid == mavlink_gen::ParamValue::kMsgId) ++param_values;
    }
};

struct SignedRig {
    hal::fake::SteppedClock clock{0};
    hal::fake::BytePipe<65536> link;
    hal::fake::PatternCamera camera{clock, 64, 48, 33333};
    fw::AppConfig config;
    fw::App* app = nullptr;
    SignedRig() {
        config.signing.enabled = true;
        config.signing.require = true;
        config.signing.key = keyOf(3);
        config.signing.unix_minus_monotonic_us = kUnixAtBoot_us;
        app = new fw::App(fw::AppHal{clock, link.endA(), camera, nullptr}, config);
    }
    ~SignedRig() { delete app; }
    void request(mavlink_gen::Signer* signer) {
        mavlink_gen::Framer framer(255, 190, signer);
        mavlink_gen::ParamRequestList req;
        req.target_system = 1;
        req.target_component = 191;
        uint8_t buf[mavlink_gen::kMaxFrameLen];
        size_t w = 0;
        (void)link.endB().write(common::ConstByteSpan(buf, framer.write(common::ByteSpan(buf, sizeof buf), req)), w);
    }
    void run(int frames, Peer& peer) {
        for (int i = 0; i < frames; ++i) {
            app->runFrame();
            uint8_t buf[4096];
            size_t n = 0;
            while (link.endB().read(common::ByteSpan(buf, sizeof buf), n) == common::Status::kOk && n > 0) {
                peer.parser.push(common::ConstByteSpan(buf, n), peer);
            }
        }
    }
};

}  // namespace

TEST_GROUP(AppSigning){};

TEST(AppSigning, EverythingKestrelSendsIsSignedWithItsKey) {
    auto owned = std::make_unique<SignedRig>();  // the App holds megabytes of buffers: not on the stack
    SignedRig& rig = *owned;
    CHECK(rig.app->init() == common::Status::kOk);
    Peer peer(keyOf(3));
    rig.run(250, peer);  // heartbeats for 2.5 s
    CHECK(peer.frames >= 2);
    LONGS_EQUAL(peer.frames, peer.verified);
    Peer stranger(keyOf(9));
    rig.run(150, stranger);
    CHECK(stranger.frames >= 1);
    LONGS_EQUAL(0, stranger.verified);
}

TEST(AppSigning, UnsignedOrWronglySignedRequestsAreRefusedWhenRequired) {
    auto owned = std::make_unique<SignedRig>();  // the App holds megabytes of buffers: not on the stack
    SignedRig& rig = *owned;
    CHECK(rig.app->init() == common::Status::kOk);
    Peer peer(keyOf(3));
    rig.request(nullptr);  // unsigned
    rig.run(50, peer);
    LONGS_EQUAL(0, peer.param_values);
    mavlink_gen::Signer wrong(keyOf(9), 2);
    wrong.setTime(mavlink_gen::signingTimestampFromUnixUs(kUnixAtBoot_us) + 100);
    rig.request(&wrong);
    rig.run(50, peer);
    LONGS_EQUAL(0, peer.param_values);
    CHECK(rig.app->mavRx().framesRefused() >= 2);
    mavlink_gen::Signer right(keyOf(3), 2);
    right.setTime(mavlink_gen::signingTimestampFromUnixUs(kUnixAtBoot_us) + 200);
    rig.request(&right);
    rig.run(100, peer);
    CHECK(peer.param_values > 10);
}
