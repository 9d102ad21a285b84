# hal/opencv: backends on OpenCV (video-file camera; OpenCV DNN on the ONNX twin of the model, on
# the CPU or the NCS2). Host builds only: the Pi cross build has no OpenCV, and its kestrel says so.
ifeq ($(TARGET),host)
HAL_OPENCV_SRCS := hal/opencv/VideoFileCamera.cpp hal/opencv/OpenCvDnnDevice.cpp
BACKEND_SRCS += $(HAL_OPENCV_SRCS)
OPENCV_SRCS += $(HAL_OPENCV_SRCS)
OPENCV_LDLIBS := -lopencv_dnn -lopencv_videoio -lopencv_imgcodecs -lopencv_imgproc -lopencv_core

TEST_SUITES += hal_opencv_tests
hal_opencv_tests_SRCS := test/SimTestMain.cpp hal/opencv/test/VideoFileCameraTest.cpp
hal_opencv_tests_LDFLAGS := $(OPENCV_LDLIBS)
hal_opencv_tests_SIM := 1

# OpenCV DNN on the ONNX twin against the int8 engine on the same input (the generated ONNX is
# read at run time from the build tree, relative to the repository root).
TEST_SUITES += opencv_dnn_tests
# The device object is linked directly too: a suite's LDFLAGS come before the archives, so
# libopencv_dnn would otherwise be searched before anything in libkestrel_hal.a needs it.
opencv_dnn_tests_SRCS := test/SimTestMain.cpp hal/opencv/test/OpenCvDnnDeviceTest.cpp \
  hal/opencv/test/OnnxParityTest.cpp hal/opencv/OpenCvDnnDevice.cpp
opencv_dnn_tests_LDFLAGS := $(OPENCV_LDLIBS)
$(addprefix $(BUILD)/obj/hal/opencv/test/,OpenCvDnnDeviceTest.o OnnxParityTest.o): \
  TEST_FLAGS += -DKESTREL_DEFAULT_ONNX='"$(BUILD)/gen/vision/default_model.onnx"' -isystem /usr/include/opencv4
$(BUILD)/test/opencv_dnn_tests: $(BUILD)/gen/vision/default_model.onnx
endif
