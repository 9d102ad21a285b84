// SPDX-License-Identifier: MIT
#include "test/no_heap/HeapGuard.hpp"

#include <atomic>
#include <cstddef>

namespace heap_guard {
namespace {
std::atomic<bool> g_armed{false};
std::atomic<uint64_t> g_allocs{0};
std::atomic<uint64_t> g_frees{0};
}  // namespace

void arm() {
    g_allocs = 0;
    g_frees = 0;
    g_armed = true;
}
void disarm() { g_armed = false; }
uint64_t allocations() { return g_allocs; }
uint64_t deallocations() { return g_frees; }

void noteAlloc() {
    if (g_armed) ++g_allocs;
}
void noteFree() {
    if (g_armed) ++g_frees;
}

}  // namespace heap_guard

// The wrappers. Mangled names are the x86-64 Itanium ABI ones (size_t = unsigned long, 'm').
extern "C" {
void* __real_malloc(size_t);
void* __real_calloc(size_t, size_t);
void* __real_realloc(void*, size_t);
void __real_free(void*);
void* __real__Znwm(size_t);
void* __real__Znam(size_t);
void* __real__ZnwmRKSt9nothrow_t(size_t, const void*);
void* __real__ZnamRKSt9nothrow_t(size_t, const void*);
void __real__ZdlPv(void*);
void __real__ZdaPv(void*);
void __real__ZdlPvm(void*, size_t);
void __real__ZdaPvm(void*, size_t);

void* __wrap_malloc(size_t n) { heap_guard::noteAlloc(); return __real_malloc(n); }
void* __wrap_calloc(size_t n, size_t s) { heap_guard::noteAlloc(); return __real_calloc(n, s); }
void* __wrap_realloc(void* p, size_t n) { heap_guard::noteAlloc(); return __real_realloc(p, n); }
void __wrap_free(void* p) { if (p != nullptr) heap_guard::noteFree(); __real_free(p); }
void* __wrap__Znwm(size_t n) { heap_guard::noteAlloc(); return __real__Znwm(n); }
void* __wrap__Znam(size_t n) { heap_guard::noteAlloc(); return __real__Znam(n); }
void* __wrap__ZnwmRKSt9nothrow_t(size_t n, const void* t) { heap_guard::noteAlloc(); return __real__ZnwmRKSt9nothrow_t(n, t); }
void* __wrap__ZnamRKSt9nothrow_t(size_t n, const void* t) { heap_guard::noteAlloc(); return __real__ZnamRKSt9nothrow_t(n, t); }
void __wrap__ZdlPv(void* p) { heap_guard::noteFree(); __real__ZdlPv(p); }
void __wrap__ZdaPv(void* p) { heap_guard::noteFree(); __real__ZdaPv(p); }
void __wrap__ZdlPvm(void* p, size_t n) { heap_guard::noteFree(); __real__ZdlPvm(p, n); }
void __wrap__ZdaPvm(void* p, size_t n) { heap_guard::noteFree(); __real__ZdaPvm(p, n); }
}
