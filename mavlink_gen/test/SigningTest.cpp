// SPDX-License-Identifier: MIT
#include <cstring>
#include <vector>

#include "CppUTest/TestHarness.h"
#include "FrameCollector.hpp"
#include "mavlink/Messages.hpp"
#include "mavlink_gen/Crc.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/Sha256.hpp"
#include "mavlink_gen/Signing.hpp"

using namespace mavlink_gen;
using mavlink_gen::test::FrameCollector;

namespace {

SigningKey makeKey(uint8_t seed) {
    SigningKey k;
    for (size_t i = 0; i < kSigningKeyLen; ++i) k.bytes[i] = static_cast<uint8_t>(seed + 7 * i);
    return k;
}

constexpr uint64_t kT0 = 123456789012u;  // an arbitrary signing time (10 us ticks since 2015)

std::vector<uint8_t> signedHeartbeat(Signer& signer, uint8_t seq, uint8_t sysid = 1) {
    Heartbeat hb;
    hb.type = 18;
    hb.custom_mode = 0x00060000u;
    uint8_t buf[kMaxFrameLen];
    const size_t n = encodeMessage(common::ByteSpan(buf, sizeof(buf)), FrameHeader{seq, sysid, 191}, hb, &signer);
    return std::vector<uint8_t>(buf, buf + n);
}

}  // namespace

TEST_GROUP(Signing) {
    SigningKey key = makeKey(3);
    Parser parser;
    FrameCollector sink;

    FrameView parse(const std::vector<uint8_t>& bytes) {
        parser.push(common::ConstByteSpan(bytes.data(), bytes.size()), sink);
        CHECK(!sink.frames.empty());
        return sink.view(sink.frames.size() - 1);
    }
};

TEST(Signing, TimestampEpochIs2015) {
    LONGS_EQUAL(0, signingTimestampFromUnixUs(1420070400ull * 1000000u));
    LONGS_EQUAL(100000, signingTimestampFromUnixUs((1420070400ull + 1u) * 1000000u));
}

TEST(Signing, SignedFrameHasFlagBlockAndVerifies) {
    // GIVEN a signer on link 7 at time T0
    Signer signer(key, 7);
    signer.setTime(kT0);
    // WHEN a frame is signed
    const std::vector<uint8_t> f = signedHeartbeat(signer, 0);
    // THEN it carries the SIGNED flag and 13 more bytes, with link id and timestamp in the block
    LONGS_EQUAL(kIncompatSigned, f[2]);
    LONGS_EQUAL(kHeaderLenV2 + f[1] + kChecksumLen + kSignatureLen, f.size());
    const FrameView v = parse(f);
    CHECK(v.is_signed);
    LONGS_EQUAL(7, v.linkId());
    CHECK(v.signatureTimestamp() == kT0);
    // AND the signature is SHA-256(key | frame up to the CRC | link id | timestamp), first 6 bytes
    Sha256 sha;
    sha.update(key.bytes, 32);
    sha.update(f.data(), f.size() - kSignatureLen + 7);
    uint8_t digest[32];
    sha.finish(digest);
    MEMCMP_EQUAL(digest, f.data() + f.size() - 6, 6);
    // AND a verifier with the same key accepts it
    Verifier verifier(key, SignPolicy::kRequireSigned);
    verifier.setTime(kT0);
    LONGS_EQUAL(static_cast<int>(Verdict::kAcceptedSigned), static_cast<int>(verifier.check(v)));
    LONGS_EQUAL(1, verifier.stats().accepted_signed);
}

TEST(Signing, TimestampsStrictlyIncreaseWithAFrozenClock) {
    Signer signer(key, 0);
    signer.setTime(kT0);
    const FrameView a = parse(signedHeartbeat(signer, 0));
    const uint64_t ta = a.signatureTimestamp();
    const FrameView b = parse(signedHeartbeat(signer, 1));
    CHECK(b.signatureTimestamp() == ta + 1u);
    // WHEN the clock moves ahead  THEN the timestamp follows it
    signer.setTime(kT0 + 1000u);
    CHECK(parse(signedHeartbeat(signer, 2)).signatureTimestamp() == kT0 + 1000u);
}

TEST(Signing, ReplayIsRejected) {
    Signer signer(key, 1);
    signer.setTime(kT0);
    const std::vector<uint8_t> f = signedHeartbeat(signer, 0);
    Verifier verifier(key, SignPolicy::kRequireSigned);
    verifier.setTime(kT0);
    // GIVEN a frame accepted once  WHEN the very same bytes arrive again  THEN it is a replay
    LONGS_EQUAL(static_cast<int>(Verdict::kAcceptedSigned), static_cast<int>(verifier.check(parse(f))));
    LONGS_EQUAL(static_cast<int>(Verdict::kReplay), static_cast<int>(verifier.check(parse(f))));
    LONGS_EQUAL(1, verifier.stats().replay);
    // AND a newer frame of the same stream is fine
    LONGS_EQUAL(static_cast<int>(Verdict::kAcceptedSigned),
                static_cast<int>(verifier.check(parse(signedHeartbeat(signer, 1)))));
}

TEST(Signing, ReplayWindowIsPerLinkId) {
    // GIVEN two links of the same sender with the same timestamp
    Signer a(key, 1);
    Signer b(key, 2);
    a.setTime(kT0);
    b.setTime(kT0);
    Verifier verifier(key, SignPolicy::kRequireSigned);
    verifier.setTime(kT0);
    LONGS_EQUAL(static_cast<int>(Verdict::kAcceptedSigned), static_cast<int>(verifier.check(parse(signedHeartbeat(a, 0)))));
    LONGS_EQUAL(static_cast<int>(Verdict::kAcceptedSigned), static_cast<int>(verifier.check(parse(signedHeartbeat(b, 0)))));
    LONGS_EQUAL(2, verifier.streamCount());
}

TEST(Signing, StaleNewStreamIsRejected) {
    Signer signer(key, 0);
    signer.setTime(kT0);
    const std::vector<uint8_t> old = signedHeartbeat(signer, 0, 1);
    const std::vector<uint8_t> recent = signedHeartbeat(signer, 1, 2);
    // GIVEN a receiver 61 s ahead  THEN a new stream at T0 is stale
    Verifier verifier(key, SignPolicy::kRequireSigned);
    verifier.setTime(kT0 + 61u * kSigningTicksPerSecond);
    LONGS_EQUAL(static_cast<int>(Verdict::kStaleStream), static_cast<int>(verifier.check(parse(old))));
    LONGS_EQUAL(1, verifier.stats().stale_stream);
    // AND one only 59 s behind is accepted
    Verifier lenient(key, SignPolicy::kRequireSigned);
    lenient.setTime(kT0 + 59u * kSigningTicksPerSecond);
    LONGS_EQUAL(static_cast<int>(Verdict::kAcceptedSigned), static_cast<int>(lenient.check(parse(recent))));
}

TEST(Signing, WrongKeyIsRejected) {
    Signer signer(makeKey(99), 0);
    signer.setTime(kT0);
    Verifier verifier(key, SignPolicy::kPermissive);
    verifier.setTime(kT0);
    LONGS_EQUAL(static_cast<int>(Verdict::kBadSignature),
                static_cast<int>(verifier.check(parse(signedHeartbeat(signer, 0)))));
    LONGS_EQUAL(1, verifier.stats().bad_signature);
}

TEST(Signing, TamperedPayloadWithFixedCrcIsRejected) {
    // GIVEN a signed frame whose payload is changed and whose CRC is recomputed to match
    Signer signer(key, 0);
    signer.setTime(kT0);
    std::vector<uint8_t> f = signedHeartbeat(signer, 0);
    f[10] ^= 0x01;
    const size_t crcAt = kHeaderLenV2 + f[1];
    uint16_t crc = crcAccumulate(f.data() + 1, crcAt - 1, kCrcInit);
    crc = crcAccumulate(Heartbeat::kCrcExtra, crc);
    f[crcAt] = static_cast<uint8_t>(crc);
    f[crcAt + 1] = static_cast<uint8_t>(crc >> 8);
    // WHEN parsed (the CRC passes) and verified  THEN the signature fails
    Verifier verifier(key, SignPolicy::kRequireSigned);
    verifier.setTime(kT0);
    LONGS_EQUAL(static_cast<int>(Verdict::kBadSignature), static_cast<int>(verifier.check(parse(f))));
}

TEST(Signing, UnsignedRejectedWhenRequiredAcceptedWhenPermissive) {
    Heartbeat hb;
    uint8_t buf[kMaxFrameLen];
    const size_t n = encodeMessage(common::ByteSpan(buf, sizeof(buf)), FrameHeader{}, hb);
    const FrameView v = parse(std::vector<uint8_t>(buf, buf + n));
    CHECK_FALSE(v.is_signed);
    Verifier strict(key, SignPolicy::kRequireSigned);
    Verifier open(key, SignPolicy::kPermissive);
    LONGS_EQUAL(static_cast<int>(Verdict::kUnsignedRejected), static_cast<int>(strict.check(v)));
    LONGS_EQUAL(static_cast<int>(Verdict::kAcceptedUnsigned), static_cast<int>(open.check(v)));
    LONGS_EQUAL(1, strict.stats().unsigned_rejected);
}

TEST(Signing, FullStreamTableRejectsNewStreams) {
    Signer signer(key, 0);
    signer.setTime(kT0);
    Verifier verifier(key, SignPolicy::kRequireSigned);
    verifier.setTime(kT0);
    for (size_t i = 0; i < kMaxSigningStreams; ++i) {
        const Verdict v = verifier.check(parse(signedHeartbeat(signer, 0, static_cast<uint8_t>(i + 1))));
        LONGS_EQUAL(static_cast<int>(Verdict::kAcceptedSigned), static_cast<int>(v));
    }
    LONGS_EQUAL(static_cast<int>(Verdict::kStreamTableFull),
                static_cast<int>(verifier.check(parse(signedHeartbeat(signer, 0, 200)))));
}
