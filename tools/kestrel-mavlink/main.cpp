// SPDX-License-Identifier: MIT
// kestrel-mavlink: decode raw/.tlog MAVLink to JSON lines, encode JSON lines to frames, sign a stream.
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#include "tools/kestrel-mavlink/KeyFile.hpp"
#include "tools/kestrel-mavlink/Streams.hpp"

namespace {

const char kUsage[] =
    "usage: kestrel-mavlink decode FILE|- [--tlog|--raw]   frames to JSON lines (.tlog detected)\n"
    "       kestrel-mavlink encode FILE|-                  JSON lines to raw MAVLink 2 frames (unsigned;\n"
    "                                                      pipe through sign to sign them)\n"
    "       kestrel-mavlink sign --key KEYFILE [--link-id N] [--timestamp T]\n"
    "                                                      sign a raw stream, stdin to stdout\n"
    "       kestrel-mavlink sample                         one JSON line per message, every field set\n"
    "  T: first signing timestamp, 10 us units since 2015-01-01 UTC (default: now)\n";

int usage(const std::string& why) {
    std::cerr << "kestrel-mavlink: " << why << '\n' << kUsage;
    return 2;
}

bool readAll(const std::string& path, std::vector<uint8_t>& data, std::string& error) {
    if (path == "-") {
        data.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
        return true;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        error = "cannot open " + path + ": " + std::strerror(errno);
        return false;
    }
    data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return true;
}

bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool parseUnsigned(const char* text, uint64_t max, uint64_t& out) {
    if (text == nullptr || *text == '\0' || *text == '-') return false;
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(text, &end, 0);
    if (errno != 0 || *end != '\0' || v > max) return false;
    out = v;
    return true;
}

int runDecode(int argc, char** argv) {
    if (argc < 3) return usage("decode needs FILE or -");
    const std::string path = argv[2];
    int forced = -1;  // -1 detect, 0 raw, 1 tlog
    for (int i = 3; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--tlog") forced = 1;
        else if (a == "--raw") forced = 0;
        else return usage("unknown decode option " + a);
    }
    std::vector<uint8_t> data;
    std::string error;
    if (!readAll(path, data, error)) {
        std::cerr << "kestrel-mavlink decode: " << error << '\n';
        return 1;
    }
    const bool tlog = forced >= 0 ? forced == 1 : (endsWith(path, ".tlog") || kestrel_mavlink::looksLikeTlog(data));
    return kestrel_mavlink::decodeBytes(data, tlog, std::cout, std::cerr);
}

int runEncode(int argc, char** argv) {
    if (argc != 3) return usage("encode needs exactly FILE or -");
    const std::string path = argv[2];
    if (path == "-") return kestrel_mavlink::encodeLines(std::cin, std::cout, std::cerr);
    std::ifstream in(path);
    if (!in) {
        std::cerr << "kestrel-mavlink encode: cannot open " << path << ": " << std::strerror(errno) << '\n';
        return 1;
    }
    return kestrel_mavlink::encodeLines(in, std::cout, std::cerr);
}

uint64_t signingNow() {
    timespec ts{};
    clock_gettime(CLOCK_REALTIME, &ts);
    const uint64_t us = static_cast<uint64_t>(ts.tv_sec) * 1000000u + static_cast<uint64_t>(ts.tv_nsec) / 1000u;
    return mavlink_gen::signingTimestampFromUnixUs(us);
}

int runSign(int argc, char** argv) {
    const char* keyPath = nullptr;
    kestrel_mavlink::SignOptions options;
    options.start_timestamp = signingNow();
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
        uint64_t v = 0;
        if (a == "--key" && value != nullptr) {
            keyPath = value;
        } else if (a == "--link-id") {
            if (!parseUnsigned(value, 255, v)) return usage("--link-id needs 0..255");
            options.link_id = static_cast<uint8_t>(v);
        } else if (a == "--timestamp") {
            if (!parseUnsigned(value, mavlink_gen::kSigningTimestampMax, v)) return usage("--timestamp needs 0..2^48-1");
            options.start_timestamp = v;
        } else {
            return usage("unknown sign option " + a);
        }
        ++i;
    }
    if (keyPath == nullptr) return usage("sign needs --key KEYFILE");
    const kestrel_mavlink::KeyFileResult key = kestrel_mavlink::loadKeyFile(keyPath, options.key.bytes);
    if (key.status != common::Status::kOk) {
        std::cerr << "kestrel-mavlink sign: " << key.message << '\n';
        return 1;
    }
    std::vector<uint8_t> data;
    std::string error;
    readAll("-", data, error);
    return kestrel_mavlink::signBytes(data, options, std::cout, std::cerr);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) return usage("no command");
    const std::string cmd = argv[1];
    if (cmd == "decode") return runDecode(argc, argv);
    if (cmd == "encode") return runEncode(argc, argv);
    if (cmd == "sign") return runSign(argc, argv);
    if (cmd == "sample") return kestrel_mavlink::sampleLines(std::cout);
    if (cmd == "--help" || cmd == "-h") {
        std::cout << kUsage;
        return 0;
    }
    return usage("unknown command " + cmd);
}
