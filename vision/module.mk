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
    vision/kernels/x86/ConvLanesAvx2.cpp vision/kernels/x86/DepthwiseAvx2.cpp \
    vision/kernels/x86/ConvVnni.cpp vision/kernels/x86/DepthwiseAvx512.cpp
  # rules.mk sets FLAGS = $(CORE_FLAGS) on core objects, so the extra -m flags go into a
  # target-specific CORE_FLAGS, which that (recursive) FLAGS picks up for these files only.
  VISION_AVX2_OBJS := $(addprefix $(BUILD)/obj/vision/kernels/x86/,ConvAvx2.o ConvLanesAvx2.o \
    DepthwiseAvx2.o)
  VISION_VNNI_OBJS := $(addprefix $(BUILD)/obj/vision/kernels/x86/,ConvVnni.o DepthwiseAvx512.o)
  $(VISION_AVX2_OBJS): CORE_FLAGS += -mavx2 -mfma
  $(VISION_VNNI_OBJS): CORE_FLAGS += -mavx2 -mfma -mavx512f -mavx512bw -mavx512vnni
else
  VISION_SRCS += vision/kernels/arm/Dispatch.cpp vision/kernels/arm/ConvNeon.cpp \
    vision/kernels/arm/DepthwiseNeon.cpp vision/kernels/arm/ConvLanesNeon.cpp
endif
CORE_SRCS += $(VISION_SRCS)

# The default model: the trained detector committed under models/ (tools/train: make model,
# make model-install), embedded as a const array; its float ONNX twin (same graph, dequantised
# weights, written by the same export) is copied beside it for OpenCV DNN (hal/opencv).
VISION_GEN := $(BUILD)/gen/vision
VISION_MODEL_SRC := models/kestrel-drone.kmodel
VISION_MODEL_SRC_ONNX := models/kestrel-drone.onnx
VISION_MODEL_BLOB := $(VISION_GEN)/default_model.kmodel
VISION_MODEL_CPP := $(VISION_GEN)/DefaultModel.cpp
VISION_MODEL_ONNX := $(VISION_GEN)/default_model.onnx
$(VISION_MODEL_CPP): $(VISION_MODEL_SRC) $(VISION_MODEL_SRC_ONNX) tools/model/embed_model.py \
    tools/model/kmodel.py
	@mkdir -p $(@D)
	@echo "  GEN     $@"
	@/usr/bin/python3 tools/model/embed_model.py --blob $(VISION_MODEL_SRC) --cpp $@
	@cp $(VISION_MODEL_SRC) $(VISION_MODEL_BLOB)
	@cp $(VISION_MODEL_SRC_ONNX) $(VISION_MODEL_ONNX)
$(VISION_MODEL_BLOB) $(VISION_MODEL_ONNX): $(VISION_MODEL_CPP)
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
ifeq ($(TARGET),host)
  # On the host the bench also times OpenCV DNN FP32 on the ONNX twin (OpenCvBench.cpp).
  kestrel-bench_SRCS += vision/bench/OpenCvBench.cpp
  OPENCV_SRCS += vision/bench/OpenCvBench.cpp
  $(BUILD)/obj/vision/bench/BenchMain.o: TEST_FLAGS += -DKESTREL_BENCH_OPENCV=1 \
    -DKESTREL_DEFAULT_ONNX='"$(VISION_MODEL_ONNX)"'
  kestrel-bench_LDLIBS := -lopencv_dnn -lopencv_core
  $(BUILD)/kestrel-bench: $(VISION_MODEL_ONNX)
endif

# make bench: the default model on the int8 engine (median and p90 per kernel set, per layer
# kind) and against OpenCV DNN FP32 on its ONNX twin, one thread each, ending with the line
# "bench: int8_ms=... opencv_ms=... ratio=..." (vision/README.md, "Measured"). One run: quote
# its medians and ratio, not a timed test.
BENCH_ARGS ?= --threads 1 --runs 100 --warmup 10 --layers
.PHONY: bench
bench: deps
	@$(MAKE) --no-print-directory TARGET=host build/host/kestrel-bench
	build/host/kestrel-bench $(BENCH_ARGS)

# fuzz-model: libFuzzer on the blob loader (and on running what it accepts), clang only, run
# for $(FUZZ_SECONDS) from a small valid seed. Its own recipe: the g++ pattern rule and the
# core archive are not used.
FUZZ_SECONDS ?= 60
VISION_FUZZ_DIR := build/fuzz/vision
VISION_FUZZ_CORE := vision/Crc32.cpp vision/ModelLoader.cpp vision/ModelValidate.cpp \
  vision/ArenaPlanner.cpp vision/Engine.cpp vision/kernels/Reference.cpp \
  vision/kernels/x86/Dispatch.cpp
VISION_FUZZ_SIMD := vision/kernels/x86/ConvAvx2.cpp vision/kernels/x86/ConvLanesAvx2.cpp \
  vision/kernels/x86/DepthwiseAvx2.cpp vision/kernels/x86/ConvVnni.cpp \
  vision/kernels/x86/DepthwiseAvx512.cpp
VISION_FUZZ_FLAGS := -std=c++17 -O1 -g -I. -fsanitize=fuzzer,address,undefined \
  -fno-sanitize-recover=undefined
.PHONY: fuzz-model
fuzz-model: vision/fuzz/ModelLoaderFuzz.cpp vision/fuzz/WriteSeed.cpp vision/test/BlobBuilder.cpp \
    $(VISION_FUZZ_CORE) $(VISION_FUZZ_SIMD)
	@mkdir -p $(VISION_FUZZ_DIR)/corpus
	clang++ -std=c++17 -O1 -I. -o $(VISION_FUZZ_DIR)/write-seed vision/fuzz/WriteSeed.cpp \
	  vision/test/BlobBuilder.cpp vision/Crc32.cpp
	$(VISION_FUZZ_DIR)/write-seed $(VISION_FUZZ_DIR)/corpus/small.kmodel
	clang++ $(VISION_FUZZ_FLAGS) -c -mavx2 -mfma vision/kernels/x86/ConvAvx2.cpp -o $(VISION_FUZZ_DIR)/ConvAvx2.o
	clang++ $(VISION_FUZZ_FLAGS) -c -mavx2 -mfma vision/kernels/x86/ConvLanesAvx2.cpp -o $(VISION_FUZZ_DIR)/ConvLanesAvx2.o
	clang++ $(VISION_FUZZ_FLAGS) -c -mavx2 -mfma vision/kernels/x86/DepthwiseAvx2.cpp -o $(VISION_FUZZ_DIR)/DepthwiseAvx2.o
	clang++ $(VISION_FUZZ_FLAGS) -c -mavx2 -mfma -mavx512f -mavx512bw -mavx512vnni \
	  vision/kernels/x86/ConvVnni.cpp -o $(VISION_FUZZ_DIR)/ConvVnni.o
	clang++ $(VISION_FUZZ_FLAGS) -c -mavx2 -mfma -mavx512f -mavx512bw \
	  vision/kernels/x86/DepthwiseAvx512.cpp -o $(VISION_FUZZ_DIR)/DepthwiseAvx512.o
	clang++ $(VISION_FUZZ_FLAGS) -o $(VISION_FUZZ_DIR)/model-fuzz vision/fuzz/ModelLoaderFuzz.cpp \
	  $(VISION_FUZZ_CORE) $(VISION_FUZZ_DIR)/ConvAvx2.o $(VISION_FUZZ_DIR)/ConvLanesAvx2.o \
	  $(VISION_FUZZ_DIR)/DepthwiseAvx2.o \
	  $(VISION_FUZZ_DIR)/ConvVnni.o $(VISION_FUZZ_DIR)/DepthwiseAvx512.o
	$(VISION_FUZZ_DIR)/model-fuzz -max_total_time=$(FUZZ_SECONDS) -max_len=65536 \
	  -print_final_stats=1 $(VISION_FUZZ_DIR)/corpus
