// SPDX-License-Identifier: MIT
#include "tools/kestrel-mavlink/Streams.hpp"

#include <string>

#include "mavlink/MessageTable.hpp"
#include "mavlink_gen/Encoder.hpp"
#include "mavlink_gen/Wire.hpp"
#include "mavlink_gen/Parser.hpp"
#include "tools/kestrel-mavlink/MavJson.hpp"

namespace kestrel_mavlink {
namespace {

using mavlink_gen::FrameView;

constexpr uint64_t kYear2000Us = 946684800ull * 1000000u;
constexpr uint64_t kYear2100Us = 4102444800ull * 1000000u;

uint64_t bigEndian64(const uint8_t* p) {
    uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
    return v;
}

bool isStx(uint8_t b) { return b == mavlink_gen::kStxV2 || b == mavlink_gen::kStxV1; }

// Length of the frame starting at p (0 if the header is incomplete).
size_t frameLength(const uint8_t* p, size_t avail) {
    if (p[0] == mavlink_gen::kStxV2) {
        if (avail < 3) return 0;
        const bool signedFrame = (p[2] & mavlink_gen::kIncompatSigned) != 0;
        return mavlink_gen::kHeaderLenV2 + p[1] + mavlink_gen::kChecksumLen + (signedFrame ? mavlink_gen::kSignatureLen : 0u);
    }
    if (avail < 2) return 0;
    return mavlink_gen::kHeaderLenV1 + p[1] + mavlink_gen::kChecksumLen;
}

class JsonSink final : public mavlink_gen::FrameSink {
public:
    explicit JsonSink(std::ostream& out) : m_out(out) {}
    void onFrame(const FrameView& frame) noexcept override { m_out << frameToJson(frame) << '\n'; }

private:
    std::ostream& m_out;
};

class SignSink final : public mavlink_gen::FrameSink {
public:
    SignSink(mavlink_gen::Signer& signer, std::ostream& out, std::ostream& err)
        : m_signer(signer), m_out(out), m_err(err) {}
    void onFrame(const FrameView& frame) noexcept override {
        ++m_index;
        if (frame.info == nullptr) {
            m_err << "kestrel-mavlink sign: frame " << m_index << " (msgid " << frame.msgid
                  << ") is not in the dialect; passed through unsigned\n";
            m_out.write(reinterpret_cast<const char*>(frame.raw.data()), static_cast<std::streamsize>(frame.raw.size()));
            ++m_passedThrough;
            return;
        }
        uint8_t payload[mavlink_gen::kMaxPayloadLen] = {};
        for (size_t i = 0; i < frame.payload.size(); ++i) payload[i] = frame.payload[i];
        uint8_t buf[mavlink_gen::kMaxFrameLen];
        const size_t n = mavlink_gen::encodeFrameV2(common::ByteSpan(buf, sizeof(buf)),
                                                    mavlink_gen::FrameHeader{frame.seq, frame.sysid, frame.compid},
                                                    frame.msgid, frame.info->crc_extra, payload, frame.info->len,
                                                    &m_signer);
        m_out.write(reinterpret_cast<const char*>(buf), static_cast<std::streamsize>(n));
    }
    size_t passedThrough() const { return m_passedThrough; }

private:
    mavlink_gen::Signer& m_signer;
    std::ostream& m_out;
    std::ostream& m_err;
    size_t m_index = 0;
    size_t m_passedThrough = 0;
};

// Feeds tlog records to the parser; on a record that does not hold a frame, reports the byte
// offset and falls back to scanning the rest as a raw stream.
int feedTlog(const std::vector<uint8_t>& data, mavlink_gen::Parser& parser, mavlink_gen::FrameSink& sink,
             std::ostream& err) {
    size_t pos = 0;
    while (pos + 8 < data.size()) {
        const uint8_t* frame = data.data() + pos + 8;
        const size_t avail = data.size() - pos - 8;
        const size_t len = isStx(frame[0]) ? frameLength(frame, avail) : 0;
        if (len == 0 || len > avail) {
            err << "kestrel-mavlink decode: byte offset " << pos
                << ": not a tlog record (timestamp + frame); scanning the rest as a raw stream\n";
            parser.push(common::ConstByteSpan(data.data() + pos, data.size() - pos), sink);
            return 1;
        }
        parser.push(common::ConstByteSpan(frame, len), sink);
        pos += 8 + len;
    }
    if (pos != data.size()) {
        err << "kestrel-mavlink decode: byte offset " << pos << ": " << data.size() - pos
            << " trailing bytes are not a whole tlog record\n";
        return 1;
    }
    return 0;
}

// Element n of the sample: printable for chars, multi-byte patterns elsewhere, negative for signed.
void putSample(mavlink_gen::FieldType t, uint32_t n, uint8_t* p) {
    namespace wire = mavlink_gen::wire;
    using mavlink_gen::FieldType;
    switch (t) {
        case FieldType::kChar: p[0] = static_cast<uint8_t>('a' + n % 26u); break;
        case FieldType::kUint8: wire::put(p, static_cast<uint8_t>(n % 250u + 1u)); break;
        case FieldType::kInt8: wire::put(p, static_cast<int8_t>(-static_cast<int>(n % 100u + 1u))); break;
        case FieldType::kUint16: wire::put(p, static_cast<uint16_t>(0x1100u + n)); break;
        case FieldType::kInt16: wire::put(p, static_cast<int16_t>(-static_cast<int>(0x1100u + n))); break;
        case FieldType::kUint32: wire::put(p, 0x11223300u + n); break;
        case FieldType::kInt32: wire::put(p, -static_cast<int32_t>(0x01223300 + static_cast<int32_t>(n))); break;
        case FieldType::kUint64: wire::put(p, static_cast<uint64_t>(0x1122334455667700ull + n)); break;
        case FieldType::kInt64: wire::put(p, static_cast<int64_t>(-(0x0122334455667700ll + static_cast<int64_t>(n)))); break;
        case FieldType::kFloat: wire::put(p, static_cast<float>(n) * 1.1f); break;
        case FieldType::kDouble: wire::put(p, static_cast<double>(n) * 1.0e-3 + 1.0e9); break;
    }
}

class LineSink final : public mavlink_gen::FrameSink {
public:
    explicit LineSink(std::ostream& out) : m_out(out) {}
    void onFrame(const FrameView& frame) noexcept override { m_out << frameToJson(frame) << '\n'; }

private:
    std::ostream& m_out;
};

}  // namespace

int sampleLines(std::ostream& out) {
    uint8_t seq = 0;
    for (const mavlink_gen::MessageInfo& m : mavlink_gen::kMessageTable) {
        uint8_t payload[mavlink_gen::kMaxPayloadLen] = {};
        uint32_t n = 1;
        for (size_t i = 0; i < m.field_count; ++i) {
            const mavlink_gen::FieldInfo& f = m.fields[i];
            const size_t count = f.array_len == 0 ? 1u : f.array_len;
            for (size_t e = 0; e < count; ++e) {
                putSample(f.type, n++, payload + f.offset + e * mavlink_gen::fieldTypeSize(f.type));
            }
        }
        uint8_t frame[mavlink_gen::kMaxFrameLen];
        const size_t len = mavlink_gen::encodeFrameV2(common::ByteSpan(frame, sizeof(frame)),
                                                      mavlink_gen::FrameHeader{seq++, 1, 191}, m.msgid, m.crc_extra,
                                                      payload, m.len, nullptr);
        mavlink_gen::Parser parser;
        LineSink sink(out);
        parser.push(common::ConstByteSpan(frame, len), sink);
    }
    return 0;
}

bool looksLikeTlog(const std::vector<uint8_t>& data) {
    if (data.size() < 9 || !isStx(data[8])) return false;
    const uint64_t t = bigEndian64(data.data());
    return t >= kYear2000Us && t < kYear2100Us;
}

int decodeBytes(const std::vector<uint8_t>& data, bool tlog, std::ostream& out, std::ostream& err) {
    mavlink_gen::Parser parser;
    JsonSink sink(out);
    int rc = 0;
    if (tlog) {
        rc = feedTlog(data, parser, sink, err);
    } else {
        parser.push(common::ConstByteSpan(data.data(), data.size()), sink);
    }
    parser.flush(sink);
    out << statsToJson(parser.stats()) << '\n';
    return rc;
}

int encodeLines(std::istream& in, std::ostream& out, std::ostream& err) {
    std::string line;
    size_t number = 0;
    int rc = 0;
    while (std::getline(in, line)) {
        ++number;
        EncodedLine encoded;
        std::string error;
        if (!jsonToFrame(line, encoded, error)) {
            err << "kestrel-mavlink encode: line " << number << ": " << error << '\n';
            rc = 1;
            continue;
        }
        if (encoded.skipped) continue;
        out.write(reinterpret_cast<const char*>(encoded.frame.data()), static_cast<std::streamsize>(encoded.frame.size()));
    }
    return rc;
}

int signBytes(const std::vector<uint8_t>& data, const SignOptions& options, std::ostream& out, std::ostream& err) {
    mavlink_gen::Signer signer(options.key, options.link_id);
    signer.setTime(options.start_timestamp);
    mavlink_gen::Parser parser;
    SignSink sink(signer, out, err);
    parser.push(common::ConstByteSpan(data.data(), data.size()), sink);
    parser.flush(sink);
    const mavlink_gen::ParserStats& s = parser.stats();
    const uint32_t dropped = s.crc_errors + s.bad_lengths + s.bad_incompat;
    if (dropped != 0) err << "kestrel-mavlink sign: " << dropped << " malformed frames dropped\n";
    return dropped != 0 || sink.passedThrough() != 0 ? 1 : 0;
}

}  // namespace kestrel_mavlink
