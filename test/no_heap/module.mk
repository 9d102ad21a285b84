# test/no_heap: the static-allocation proof (run by make test and make check). Host ABI only:
# the wrapped operator new/delete symbols are the x86-64 mangled names.
NO_HEAP_WRAPS := malloc calloc realloc free _Znwm _Znam _ZnwmRKSt9nothrow_t _ZnamRKSt9nothrow_t \
  _ZdlPv _ZdaPv _ZdlPvm _ZdaPvm
TEST_SUITES += no_heap_tests
no_heap_tests_SRCS := test/no_heap/NoHeapMain.cpp test/no_heap/HeapGuard.cpp test/no_heap/NoHeapTest.cpp
no_heap_tests_LDFLAGS := $(foreach s,$(NO_HEAP_WRAPS),-Wl,--wrap=$(s))
