# common/: fixed-capacity containers, Status and Span — header-only core shared by every folder.
TEST_SUITES += common_tests
common_tests_SRCS := test/TestMain.cpp common/test/FixedVectorTest.cpp common/test/RingTest.cpp \
  common/test/PoolTest.cpp
common_tests_PORTABLE := 1
