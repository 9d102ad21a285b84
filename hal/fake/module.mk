# hal/fake: deterministic test doubles (stepped clock, in-memory byte pipe, pattern camera).
# Portable C++ with no POSIX, so they are built into the backend archive for every target.
BACKEND_SRCS += hal/fake/PatternCamera.cpp
