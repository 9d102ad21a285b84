# SPDX-License-Identifier: MIT
# kestrel — the one build. GNU Make only; every folder adds its sources in its module.mk.
#   make            host build of everything (build/host/)
#   make run        fly the executive on fake HAL and print its timing table
#   make test       every CppUTest suite, closing with "tests: N passed, M failed"
#   make cross      onboard binary for the Pi (ARCH=armhf default, ARCH=aarch64 for 64-bit Pi OS)
#   make cross-test portable suites built for ARCH and run under qemu-user
#   make check      no-heap test, link check, banned-constructs check (and their own tests)
#   make budget     section sizes of the onboard binary and every static pool's high-water mark
#   make bench      the int8 engine per kernel set, and against OpenCV DNN FP32 (vision/README.md)
#   make timing-report  docs/timing/report.md with its jitter picture
.DEFAULT_GOAL := all
SHELL := /bin/bash

TARGET ?= host
ARCH ?= armhf
BUILD := build/$(TARGET)

include mk/toolchain.mk
include mk/flags.mk

# Lists the module.mk fragments append to.
CORE_SRCS :=
BACKEND_SRCS :=
SIM_SRCS :=
OPENCV_SRCS :=
TEST_SUITES :=
PROGRAMS :=
GENERATED :=
CHECKS :=

include $(sort $(wildcard */module.mk */*/module.mk))

include mk/rules.mk
include mk/targets.mk
