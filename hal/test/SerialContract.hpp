// SPDX-License-Identifier: MIT
#pragma once
#include <cstddef>

#include "hal/SerialPort.hpp"

namespace hal::test {

// What a backend supplies to run the SerialPort contract: two connected ends and a way to wait.
class SerialRig {
public:
    // Opens the link; false (with the test failing) when it cannot be set up.
    virtual bool open() = 0;
    virtual SerialPort& a() = 0;
    virtual SerialPort& b() = 0;
    // Blocks until either end can make progress or a short slice passes; false once the rig's
    // generous overall deadline has passed. An in-memory link returns true at once.
    virtual bool wait() = 0;
    // A write of this many bytes cannot be taken whole without a reader.
    virtual size_t overflowBytes() const = 0;

protected:
    ~SerialRig() = default;
};

// The behaviours, written once. Each fails the running CppUTest test when the backend is wrong.
void serialEmptyReadIsWouldBlockWithZero(SerialRig& rig);
void serialRoundTripsBothWays(SerialRig& rig);
void serialCarriesA4KiBBurstIntact(SerialRig& rig);
void serialReportsPartialWritesTruthfully(SerialRig& rig);

}  // namespace hal::test

// Instantiates every behaviour for TEST_GROUP(group), which must have a member `rig`.
#define KESTREL_SERIAL_CONTRACT(group)                                                          \
    TEST(group, EmptyReadIsWouldBlockWithZero) { hal::test::serialEmptyReadIsWouldBlockWithZero(rig); } \
    TEST(group, RoundTripsBothWays) { hal::test::serialRoundTripsBothWays(rig); }               \
    TEST(group, CarriesA4KiBBurstIntact) { hal::test::serialCarriesA4KiBBurstIntact(rig); }     \
    TEST(group, ReportsPartialWritesTruthfully) { hal::test::serialReportsPartialWritesTruthfully(rig); }
