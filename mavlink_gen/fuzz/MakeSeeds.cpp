// SPDX-License-Identifier: MIT
// Writes the fuzzer's seed corpus: one valid v2 frame per message (every field set), a signed and
// a v1 frame, and a stream with all of them behind garbage.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "mavlink/MessageTable.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/Signing.hpp"

using namespace mavlink_gen;

namespace {

bool writeFile(const std::string& path, const std::vector<uint8_t>& bytes) {
    FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) return false;
    const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    return std::fclose(f) == 0 && ok;
}

std::vector<uint8_t> frameFor(const MessageInfo& m, uint8_t seq, Signer* signer) {
    uint8_t payload[kMaxPayloadLen] = {};
    for (size_t i = 0; i < m.len; ++i) payload[i] = static_cast<uint8_t>(i * 37u + seq + 1u);
    uint8_t buf[kMaxFrameLen];
    const size_t n = encodeFrameV2(common::ByteSpan(buf, sizeof(buf)), FrameHeader{seq, 1, 191}, m.msgid, m.crc_extra,
                                   payload, m.len, signer);
    return std::vector<uint8_t>(buf, buf + n);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUTPUT_DIR\n", argv[0]);
        return 2;
    }
    const std::string dir = argv[1];
    SigningKey key;
    for (size_t i = 0; i < kSigningKeyLen; ++i) key.bytes[i] = static_cast<uint8_t>(i);
    Signer signer(key, 1);
    signer.setTime(1000000u);
    std::vector<uint8_t> stream;
    uint8_t seq = 0;
    for (const MessageInfo& m : kMessageTable) {
        const std::vector<uint8_t> f = frameFor(m, seq++, nullptr);
        if (!writeFile(dir + "/v2_" + m.name, f)) return 1;
        const std::vector<uint8_t> s = frameFor(m, seq++, &signer);
        if (!writeFile(dir + "/signed_" + m.name, s)) return 1;
        stream.insert(stream.end(), {0xFD, 0x13, 0xFE, 0x00});
        stream.insert(stream.end(), f.begin(), f.end());
        stream.insert(stream.end(), s.begin(), s.end());
        if (m.msgid <= 0xFFu) {
            uint8_t payload[kMaxPayloadLen] = {};
            for (size_t i = 0; i < m.min_len; ++i) payload[i] = static_cast<uint8_t>(i + 1u);
            uint8_t buf[kMaxFrameLen];
            const size_t n = encodeFrameV1(common::ByteSpan(buf, sizeof(buf)), FrameHeader{seq++, 2, 1}, m.msgid,
                                           m.crc_extra, payload, m.min_len);
            if (!writeFile(dir + "/v1_" + m.name, std::vector<uint8_t>(buf, buf + n))) return 1;
        }
    }
    if (!writeFile(dir + "/stream_all", stream)) return 1;
    std::printf("fuzz seeds: %zu messages written to %s\n", kMessageCount, dir.c_str());
    return 0;
}
