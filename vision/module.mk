# SPDX-License-Identifier: MIT
# vision/: the int8 SSD engine — model blob loader, arena planner, graph executor with sliced
# steps, reference and optimised kernels, preprocessing and SSD decoding. Core code.
VISION_SRCS := vision/Crc32.cpp vision/ModelLoader.cpp vision/ModelValidate.cpp \
  vision/ArenaPlanner.cpp vision/Engine.cpp vision/kernels/Reference.cpp vision/SsdDecoder.cpp \
  vision/Preprocess.cpp

# Optimised kernels: each file gets exactly the instruction set it is written for; which
# files exist in a build is the platform choice (x86 picks among them at run time).
ifeq ($(TARGET),host)
  VISION_SRCS += vision/kernels/x86/Dispatch.cpp vision/kernels/x86/ConvAvx2.cpp \
    vision/kernels/x86/DepthwiseAvx2.cpp vision/kernels/x86/ConvVnni.cpp
  # rules.mk sets FLAGS = $(CORE_FLAGS) on core objects, so the extra -m flags go into a
  # target-specific CORE_FLAGS, which that (recursive) FLAGS picks up for these files only.
  VISION_AVX2_OBJS := $(addprefix $(BUILD)/obj/vision/kernels/x86/,ConvAvx2.o DepthwiseAvx2.o)
  VISION_VNNI_OBJS := $(BUILD)/obj/vision/kernels/x86/ConvVnni.o
  $(VISION_AVX2_OBJS): CORE_FLAGS += -mavx2 -mfma
  $(VISION_VNNI_OBJS): CORE_FLAGS += -mavx2 -mfma -mavx512f -mavx512bw -mavx512vnni
else
  VISION_SRCS += vision/kernels/arm/Dispatch.cpp vision/kernels/arm/ConvNeon.cpp \
    vision/kernels/arm/DepthwiseNeon.cpp
endif
CORE_SRCS += $(VISION_SRCS)

# The default model: random weights of the real architecture until the trained one lands,
# generated at build time (deterministic seed) and embedded as a const array.
VISION_GEN := $(BUILD)/gen/vision
VISION_MODEL_BLOB := $(VISION_GEN)/default_model.kmodel
VISION_MODEL_CPP := $(VISION_GEN)/DefaultModel.cpp
$(VISION_MODEL_CPP): tools/model/make_random_model.py
	@mkdir -p $(@D)
	@echo "  GEN     $@"
	@/usr/bin/python3 tools/model/make_random_model.py --blob $(VISION_MODEL_BLOB) --cpp $@
$(VISION_MODEL_BLOB): $(VISION_MODEL_CPP)
CORE_SRCS += $(VISION_MODEL_CPP)

TEST_SUITES += vision_tests
vision_tests_SRCS := test/TestMain.cpp vision/test/QuantMathTest.cpp vision/test/Crc32Test.cpp \
  vision/test/ModelLoaderTest.cpp vision/test/ArenaPlannerTest.cpp \
  vision/test/ReferenceKernelTest.cpp vision/test/EngineTest.cpp vision/test/BlobBuilder.cpp \
  vision/test/KernelExactTest.cpp vision/test/SsdDecoderTest.cpp \
  vision/test/PreprocessTest.cpp
vision_tests_PORTABLE := 1

# The whole default model (reference vs every optimised set). Portable too, but slow under
# qemu, so it is its own suite.
TEST_SUITES += vision_model_tests
vision_model_tests_SRCS := test/TestMain.cpp vision/test/DefaultModelTest.cpp
vision_model_tests_PORTABLE := 1

PROGRAMS += kestrel-bench
kestrel-bench_SRCS := vision/bench/BenchMain.cpp
