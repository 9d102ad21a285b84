# SPDX-License-Identifier: MIT
# Compiler and emulator per target. The Pi 3B+ is a Cortex-A53; Raspberry Pi OS 32-bit is armhf.
ifeq ($(TARGET),host)
  CXX := g++
  AR := ar
  NM := nm
  SIZE := size
  ARCH_FLAGS :=
  EMULATOR :=
else ifeq ($(TARGET),armhf)
  CXX := arm-linux-gnueabihf-g++
  AR := arm-linux-gnueabihf-ar
  NM := arm-linux-gnueabihf-nm
  SIZE := arm-linux-gnueabihf-size
  ARCH_FLAGS := -mcpu=cortex-a53 -mfpu=neon-fp-armv8 -mfloat-abi=hard
  EMULATOR := qemu-arm -L /usr/arm-linux-gnueabihf
else ifeq ($(TARGET),aarch64)
  CXX := aarch64-linux-gnu-g++
  AR := aarch64-linux-gnu-ar
  NM := aarch64-linux-gnu-nm
  SIZE := aarch64-linux-gnu-size
  ARCH_FLAGS := -mcpu=cortex-a53
  EMULATOR := qemu-aarch64 -L /usr/aarch64-linux-gnu
else
  $(error TARGET must be host, armhf or aarch64 (got '$(TARGET)'))
endif
