// SPDX-License-Identifier: MIT
// Test main for simulator suites: yaml-cpp and OpenCV keep process-lifetime allocations from
// their first use, which CppUTest's per-test leak check would report as leaks of whichever test
// came first. The simulator is an edge where the heap is allowed, so the check is off here.
#include "CppUTest/CommandLineTestRunner.h"
#include "CppUTest/MemoryLeakDetector.h"
#include "CppUTest/MemoryLeakWarningPlugin.h"

int main(int argc, char** argv) {
    MemoryLeakWarningPlugin::turnOffNewDeleteOverloads();
    MemoryLeakWarningPlugin::getGlobalDetector()->disable();
    return CommandLineTestRunner::RunAllTests(argc, argv);
}
