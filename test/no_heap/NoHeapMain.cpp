// SPDX-License-Identifier: MIT
// CppUTest's leak detector replaces global new/delete with its own bookkeeping; in this
// executable it is switched off so that every allocation reaches the counting wrappers.
#include "CppUTest/CommandLineTestRunner.h"
#include "CppUTest/MemoryLeakWarningPlugin.h"

int main(int argc, char** argv) {
    MemoryLeakWarningPlugin::turnOffNewDeleteOverloads();
    return CommandLineTestRunner::RunAllTests(argc, argv);
}
