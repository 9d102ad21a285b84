# hal/sim: simulator backends (image-sequence camera, PGM/PPM loader). Portable C++ and stdio only.
BACKEND_SRCS += hal/sim/ImageSequenceCamera.cpp hal/sim/PnmFile.cpp

TEST_SUITES += hal_sim_tests
hal_sim_tests_SRCS := test/TestMain.cpp hal/sim/test/ImageSequenceCameraTest.cpp hal/sim/test/PnmFileTest.cpp
hal_sim_tests_PORTABLE := 1
