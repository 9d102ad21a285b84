// SPDX-License-Identifier: MIT
// TermiosSerial and PtyPair on the host's real tty layer. The byte-stream contract itself (round
// trips, bursts, partial writes) is in hal/test and runs against the pty pair too.
#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cstring>

#include "hal/linux/PtyPair.hpp"
#include "hal/linux/TermiosSerial.hpp"

#include "CppUTest/TestHarness.h"

using common::Status;
using hal::linux::PtyPair;
using hal::linux::TermiosSerial;

namespace {
// Waits (bounded, not a fixed sleep) until fd has something to read.
bool waitReadable(int fd) {
    pollfd p{fd, POLLIN, 0};
    return ::poll(&p, 1, 5000) > 0;
}
}  // namespace

TEST_GROUP(TermiosSerial) {
    TermiosSerial port;
    PtyPair pty;
};

TEST(TermiosSerial, MissingDeviceIsACleanNotOpenWithTheReason) {
    // GIVEN a path with no device WHEN it is opened
    const Status s = port.open("/dev/does-not-exist-kestrel", 921600);
    // THEN kNotOpen, a readable reason, and reads/writes refuse instead of crashing
    CHECK(s == Status::kNotOpen);
    CHECK(std::strstr(port.lastError(), "/dev/does-not-exist-kestrel") != nullptr);
    CHECK(std::strstr(port.lastError(), "No such file") != nullptr);
    CHECK_FALSE(port.isOpen());
    uint8_t b[4] = {1, 2, 3, 4};
    size_t n = 99;
    CHECK(port.read(common::ByteSpan(b), n) == Status::kNotOpen);
    LONGS_EQUAL(0, n);
    CHECK(port.write(common::ConstByteSpan(b, 4), n) == Status::kNotOpen);
}

TEST(TermiosSerial, UnsupportedBaudIsInvalidBeforeTouchingTheDevice) {
    CHECK(port.open("/dev/does-not-exist-kestrel", 12345) == Status::kInvalid);
    CHECK(std::strstr(port.lastError(), "12345") != nullptr);
    CHECK_FALSE(TermiosSerial::isSupportedBaud(250000));
}

TEST(TermiosSerial, TableHasTheCompanionLinkRates) {
    const uint32_t rates[] = {57600, 115200, 230400, 460800, 500000, 921600, 1000000, 1500000};
    for (uint32_t r : rates) CHECK(TermiosSerial::isSupportedBaud(r));
}

TEST(TermiosSerial, PathThatIsNotATtyIsInvalid) {
    CHECK(port.open("/dev/null", 115200) == Status::kInvalid);
    CHECK_FALSE(port.isOpen());
    CHECK(std::strstr(port.lastError(), "/dev/null") != nullptr);
}

TEST(TermiosSerial, PortIsRaw8N1WithoutFlowControlAndNonBlocking) {
    // GIVEN a pty slave opened at 921600
    CHECK(pty.open(921600) == Status::kOk);
    termios tio{};
    CHECK(tcgetattr(pty.slave().nativeHandle(), &tio) == 0);
    // THEN the line is 8 data bits, no parity, one stop bit, no RTS/CTS, no XON/XOFF,
    // no echo, no canonical lines, no CR/LF translation, and the descriptor does not block
    CHECK((tio.c_cflag & CSIZE) == CS8);
    CHECK((tio.c_cflag & (PARENB | CSTOPB | CRTSCTS)) == 0);
    CHECK((tio.c_cflag & (CLOCAL | CREAD)) == (CLOCAL | CREAD));
    CHECK((tio.c_iflag & (IXON | IXOFF | ICRNL | INLCR | ISTRIP)) == 0);
    CHECK((tio.c_lflag & (ECHO | ICANON | ISIG | IEXTEN)) == 0);
    CHECK((tio.c_oflag & OPOST) == 0);
    CHECK(cfgetospeed(&tio) == B921600);
    CHECK(cfgetispeed(&tio) == B921600);
    CHECK((fcntl(pty.slave().nativeHandle(), F_GETFL) & O_NONBLOCK) != 0);
    CHECK((fcntl(pty.master().nativeHandle(), F_GETFL) & O_NONBLOCK) != 0);
    LONGS_EQUAL(921600, pty.slave().baud());
    CHECK(std::strncmp(pty.slavePath(), "/dev/pts/", 9) == 0);
}

TEST(TermiosSerial, BinaryBytesPassUntranslated) {
    // GIVEN the bytes a cooked tty would eat or change (CR, LF, XON, XOFF, ^C, DEL, 0xFD)
    CHECK(pty.open(115200) == Status::kOk);
    const uint8_t msg[] = {0x0D, 0x0A, 0x11, 0x13, 0x03, 0x7F, 0xFD, 0x00, 0x04};
    size_t n = 0;
    CHECK(pty.master().write(common::ConstByteSpan(msg, sizeof msg), n) == Status::kOk);
    LONGS_EQUAL(sizeof msg, n);
    // WHEN the other end reads them THEN they arrive exactly
    uint8_t got[32] = {};
    size_t total = 0;
    for (int i = 0; i < 100 && total < sizeof msg; ++i) {
        CHECK(waitReadable(pty.slave().nativeHandle()));
        CHECK(pty.slave().read(common::ByteSpan(got + total, sizeof got - total), n) == Status::kOk);
        total += n;
    }
    LONGS_EQUAL(sizeof msg, total);
    MEMCMP_EQUAL(msg, got, sizeof msg);
    LONGS_EQUAL(sizeof msg, pty.master().counters().bytes_out);
    LONGS_EQUAL(sizeof msg, pty.slave().counters().bytes_in);
}

TEST(TermiosSerial, HangupOfThePeerIsAnIoError) {
    // GIVEN an open pair WHEN the master side goes away (like a USB adapter pulled out)
    CHECK(pty.open(921600) == Status::kOk);
    pty.master().close();
    // THEN the slave's reads and writes report kIoError and count it, and never block
    uint8_t b[8] = {};
    size_t n = 0;
    CHECK(pty.slave().read(common::ByteSpan(b), n) == Status::kIoError);
    LONGS_EQUAL(0, n);
    CHECK(pty.slave().write(common::ConstByteSpan(b, 8), n) == Status::kIoError);
    CHECK(pty.slave().counters().errors >= 2);
    CHECK(std::strlen(pty.slave().lastError()) > 0);
}

TEST(TermiosSerial, ClosedSlaveIsAnIoErrorOnTheMaster) {
    CHECK(pty.open(921600) == Status::kOk);
    pty.slave().close();
    uint8_t b[8] = {};
    size_t n = 0;
    CHECK(pty.master().read(common::ByteSpan(b), n) == Status::kIoError);
}

TEST(TermiosSerial, DestructionClosesTheDescriptor) {
    int fd = -1;
    {
        TermiosSerial local;
        CHECK(local.open("/dev/ptmx", 57600) == Status::kOk);
        fd = local.nativeHandle();
        CHECK(fcntl(fd, F_GETFD) != -1);
    }
    CHECK(fcntl(fd, F_GETFD) == -1);
}
