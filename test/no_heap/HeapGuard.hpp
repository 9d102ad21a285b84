// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

// Counts every heap call made while armed. The test executable is linked with
// -Wl,--wrap=malloc,... and --wrap for the global operator new/delete symbols, so each call from
// any object file in the link passes through the counters below before reaching the allocator.
namespace heap_guard {

void arm();
void disarm();
uint64_t allocations();    // malloc, calloc, realloc, operator new / new[] (all forms)
uint64_t deallocations();  // free, operator delete / delete[] (all forms)

}  // namespace heap_guard
