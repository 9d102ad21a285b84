# hal/tlog: QGroundControl .tlog recording of every frame the router sees (an edge: POSIX files).
BACKEND_SRCS += hal/tlog/TlogFile.cpp

# Needs the host's file system.
TEST_SUITES += hal_tlog_tests
hal_tlog_tests_SRCS := test/TestMain.cpp hal/tlog/test/TlogFileTest.cpp
