# firmware/: the cyclic executive, the App that owns every component, the composition roots.
CORE_SRCS += firmware/Executive.cpp firmware/Log.cpp

TEST_SUITES += executive_tests
executive_tests_SRCS := test/TestMain.cpp firmware/test/ExecutiveTest.cpp \
  firmware/test/JobSlicerTest.cpp firmware/test/JitterHistogramTest.cpp
executive_tests_PORTABLE := 1
