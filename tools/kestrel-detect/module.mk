# SPDX-License-Identifier: MIT
# kestrel-detect: the firmware's detect pipeline on images, folders and videos (host only: OpenCV
# reads and writes the files, and runs the ONNX twin for --engine opencv).
ifeq ($(TARGET),host)
KDETECT_SRCS := tools/kestrel-detect/main.cpp tools/kestrel-detect/Detector.cpp \
  tools/kestrel-detect/Inputs.cpp tools/kestrel-detect/Output.cpp
OPENCV_SRCS += $(KDETECT_SRCS)
PROGRAMS += kestrel-detect
kestrel-detect_SRCS := $(KDETECT_SRCS)
kestrel-detect_LDLIBS := -lopencv_dnn -lopencv_videoio -lopencv_imgcodecs -lopencv_imgproc -lopencv_core
$(BUILD)/obj/tools/kestrel-detect/main.o: BACKEND_FLAGS += \
  -DKESTREL_DEFAULT_ONNX='"$(BUILD)/gen/vision/default_model.onnx"'
$(BUILD)/kestrel-detect: $(BUILD)/gen/vision/default_model.onnx

# Runs the built binary on a temporary folder of generated images (one corrupt) and a video.
TEST_SUITES += kestrel_detect_tests
kestrel_detect_tests_SRCS := test/SimTestMain.cpp tools/kestrel-detect/test/KestrelDetectTest.cpp \
  tools/kestrel-detect/Output.cpp tools/kestrel-detect/Inputs.cpp
kestrel_detect_tests_SIM := 1
$(BUILD)/obj/tools/kestrel-detect/test/KestrelDetectTest.o: TEST_FLAGS += \
  -DKESTREL_DETECT_BIN='"$(BUILD)/kestrel-detect"'
$(BUILD)/test/kestrel_detect_tests: $(BUILD)/kestrel-detect
endif
