// SPDX-License-Identifier: MIT
#include "firmware/main/Options.hpp"

#include <cstring>

#include "CppUTest/TestHarness.h"

namespace {
fw::ParseResult parse(std::initializer_list<const char*> args, fw::Options& o) {
    const char* argv[16] = {"kestrel"};
    int argc = 1;
    for (const char* a : args) argv[argc++] = a;
    return fw::parseOptions(argc, argv, o);
}
}  // namespace

TEST_GROUP(Options){};

TEST(Options, FullOnboardCommandLine) {
    fw::Options o;
    const auto r = parse({"--mavlink", "serial:/dev/serial0:921600", "--camera", "v4l2:/dev/video0",
                          "--accel", "ncs2", "--params", "k.params", "--log", "/var/log/kestrel"}, o);
    CHECK_TRUE(r.ok);
    CHECK(o.mavlink.kind == fw::LinkKind::kSerial);
    STRCMP_EQUAL("/dev/serial0", o.mavlink.path_or_host);
    LONGS_EQUAL(921600, o.mavlink.baud);
    CHECK(o.camera == fw::CameraKind::kV4l2);
    STRCMP_EQUAL("/dev/video0", o.camera_path);
    CHECK(o.accel == fw::AccelKind::kNcs2);
    STRCMP_EQUAL("k.params", o.params_file);
    STRCMP_EQUAL("/var/log/kestrel", o.log_dir);
}

TEST(Options, UdpForms) {
    fw::LinkSpec s;
    CHECK_TRUE(fw::parseLinkSpec("udp:127.0.0.1:14540", s));
    CHECK(s.kind == fw::LinkKind::kUdpClient);
    STRCMP_EQUAL("127.0.0.1", s.path_or_host);
    LONGS_EQUAL(14540, s.port);
    CHECK_TRUE(fw::parseLinkSpec("udpin:14550", s));
    CHECK(s.kind == fw::LinkKind::kUdpServer);
    LONGS_EQUAL(14550, s.port);
}

TEST(Options, MalformedLinkSpecsAreRefused) {
    fw::LinkSpec s;
    CHECK_FALSE(fw::parseLinkSpec("serial:/dev/ttyS0", s));      // no baud
    CHECK_FALSE(fw::parseLinkSpec("serial:/dev/ttyS0:fast", s)); // baud not a number
    CHECK_FALSE(fw::parseLinkSpec("udp:host:70000", s));         // port out of range
    CHECK_FALSE(fw::parseLinkSpec("udpin:0", s));
    CHECK_FALSE(fw::parseLinkSpec("tcp:host:5760", s));
    CHECK_FALSE(fw::parseLinkSpec("udp::14540", s));             // empty host
}

TEST(Options, UnknownOptionIsNamedInTheError) {
    fw::Options o;
    const auto r = parse({"--camera", "fake", "--frobnicate"}, o);
    CHECK_FALSE(r.ok);
    CHECK(std::strstr(r.error, "--frobnicate") != nullptr);
}

TEST(Options, BadValueNamesOptionAndValue) {
    fw::Options o;
    const auto r = parse({"--accel", "tpu"}, o);
    CHECK_FALSE(r.ok);
    CHECK(std::strstr(r.error, "--accel") != nullptr);
    CHECK(std::strstr(r.error, "tpu") != nullptr);
}

TEST(Options, MissingValueIsAnError) {
    fw::Options o;
    const auto r = parse({"--mavlink"}, o);
    CHECK_FALSE(r.ok);
    CHECK(std::strstr(r.error, "--mavlink") != nullptr);
}

TEST(Options, DurationMustBePositive) {
    fw::Options o;
    CHECK_FALSE(parse({"--duration-s", "-3"}, o).ok);
    CHECK_FALSE(parse({"--duration-s", "abc"}, o).ok);
    CHECK_TRUE(parse({"--duration-s", "2.5"}, o).ok);
    DOUBLES_EQUAL(2.5, o.duration_s, 1e-12);
}

TEST(Options, HelpAndFlags) {
    fw::Options o;
    CHECK_TRUE(parse({"--help", "--timing", "--budget"}, o).ok);
    CHECK_TRUE(o.help);
    CHECK_TRUE(o.print_timing);
    CHECK_TRUE(o.print_budget);
}

TEST(Options, SigningKeyAndRequire) {
    fw::Options o;
    CHECK_TRUE(parse({"--signing-key", "/etc/kestrel/key", "--signing-require"}, o).ok);
    STRCMP_EQUAL("/etc/kestrel/key", o.signing_key);
    CHECK_TRUE(o.signing_require);
    fw::Options p;
    const auto r = parse({"--signing-require"}, p);
    CHECK_FALSE(r.ok);
    CHECK(std::strstr(r.error, "--signing-key") != nullptr);
}

TEST(Options, GroundStationLink) {
    fw::Options o;
    CHECK_TRUE(parse({"--gcs", "udp:127.0.0.1:14550"}, o).ok);
    CHECK_TRUE(o.has_gcs);
    LONGS_EQUAL(14550, o.gcs.port);
    fw::Options p;
    CHECK_FALSE(parse({"--gcs", "serial:/dev/ttyS1:57600"}, p).ok);  // UDP only
}
