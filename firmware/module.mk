# firmware/: the cyclic executive, the App that owns every component, the composition roots.
CORE_SRCS += firmware/Executive.cpp firmware/Log.cpp firmware/App.cpp \
  firmware/tasks/CameraTask.cpp firmware/tasks/Int8DetectTask.cpp firmware/tasks/GncTask.cpp \
  firmware/link/FrameQueue.cpp firmware/link/LinkSet.cpp firmware/link/MavRxTask.cpp firmware/link/HeartbeatTask.cpp \
  firmware/detect/DetectionDatagram.cpp firmware/detect/DetectionInTask.cpp firmware/detect/WindowSchedule.cpp firmware/detect/ModelClasses.cpp \
  firmware/params/GuidanceParamTable.cpp

TEST_SUITES += executive_tests
executive_tests_SRCS := test/TestMain.cpp firmware/test/ExecutiveTest.cpp \
  firmware/test/JobSlicerTest.cpp firmware/test/JitterHistogramTest.cpp \
  firmware/test/OptionsTest.cpp firmware/main/Options.cpp firmware/test/OutboxTest.cpp \
  firmware/test/DetectionDatagramTest.cpp firmware/test/WindowScheduleTest.cpp \
  firmware/test/ModelClassesTest.cpp
executive_tests_PORTABLE := 1

CORE_SRCS += firmware/TimingReport.cpp

# The composition root is an edge: it opens POSIX devices and may allocate before App::init().
PROGRAMS += kestrel
kestrel_SRCS := firmware/main/main.cpp firmware/main/Options.cpp firmware/main/LogFile.cpp
ifeq ($(TARGET),host)
kestrel_SRCS += firmware/main/VideoCameraOpenCv.cpp firmware/main/AcceleratorOpenCv.cpp
kestrel_LDLIBS := -lopencv_dnn -lopencv_videoio -lopencv_imgcodecs -lopencv_imgproc -lopencv_core
else
kestrel_SRCS += firmware/main/VideoCameraNone.cpp firmware/main/AcceleratorNone.cpp
endif

# The App as a ground station's parameter peer (host: the whole firmware on fake HAL).
TEST_SUITES += app_tests
app_tests_SRCS := test/TestMain.cpp firmware/test/AppParamTest.cpp firmware/test/AppSigningTest.cpp \
  firmware/test/DetectAcceleratorTest.cpp
