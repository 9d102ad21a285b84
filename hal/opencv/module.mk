# hal/opencv: backends on OpenCV (video-file camera; the NCS2 through OpenCV DNN comes with the
# vision work). Host builds only: the Pi cross build has no OpenCV, and its kestrel says so.
ifeq ($(TARGET),host)
HAL_OPENCV_SRCS := hal/opencv/VideoFileCamera.cpp
BACKEND_SRCS += $(HAL_OPENCV_SRCS)
OPENCV_SRCS += $(HAL_OPENCV_SRCS)
OPENCV_LDLIBS := -lopencv_videoio -lopencv_imgcodecs -lopencv_imgproc -lopencv_core

TEST_SUITES += hal_opencv_tests
hal_opencv_tests_SRCS := test/SimTestMain.cpp hal/opencv/test/VideoFileCameraTest.cpp
hal_opencv_tests_LDFLAGS := $(OPENCV_LDLIBS)
hal_opencv_tests_SIM := 1
endif
