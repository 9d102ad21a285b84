# SPDX-License-Identifier: MIT
# Core code (common/, firmware/, vision/, guidance/, mavlink_gen/, hal interfaces) is held to the
# house rules: no exceptions, no RTTI, every warning an error. Backends and tests sit at the
# edges and may use the standard library freely, but still build warning-free.
OPT ?= -O2
INCLUDES := -I. -I$(BUILD)/gen -isystem /usr/include/eigen3
COMMON_FLAGS := -std=c++17 $(OPT) -g $(ARCH_FLAGS) -MMD -MP $(INCLUDES) -Wall -Wextra -Werror \
  -DEIGEN_RUNTIME_NO_MALLOC -DEIGEN_MPL2_ONLY
CORE_FLAGS := $(COMMON_FLAGS) -fno-exceptions -fno-rtti -fno-threadsafe-statics \
  -Wshadow -Wconversion -Wdouble-promotion -Wnon-virtual-dtor -Wvla -Wsign-conversion
BACKEND_FLAGS := $(COMMON_FLAGS) -Wshadow -Wnon-virtual-dtor
TEST_FLAGS := $(COMMON_FLAGS) -Wno-unused-parameter
LDFLAGS_ALL := $(ARCH_FLAGS)
LDLIBS_ALL := -lpthread
CPPUTEST_LIBS := -lCppUTest -lCppUTestExt
