# hal/params: kestrel's parameters on disk (QGroundControl .params format, atomic save, autosave
# after changes settle). An edge: POSIX file I/O over the core ParamServer's checked set path.
BACKEND_SRCS += hal/params/ParamFile.cpp hal/params/ParamAutosave.cpp hal/params/ParamSaveStatic.cpp

# Needs the host's file system.
TEST_SUITES += hal_params_tests
hal_params_tests_SRCS := test/TestMain.cpp hal/params/test/ParamFileTest.cpp hal/params/test/ParamAutosaveTest.cpp \
  hal/params/test/ParamSaveStaticTest.cpp
