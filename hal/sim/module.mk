# hal/sim: simulator backends: the image-sequence camera and PGM/PPM loader (portable C++ and
# stdio), the frame ring and sim camera (portable), and the ring in a shared file (POSIX).
BACKEND_SRCS += hal/sim/ImageSequenceCamera.cpp hal/sim/PnmFile.cpp hal/sim/FrameRing.cpp hal/sim/SimCamera.cpp \
  hal/sim/RingFile.cpp

TEST_SUITES += hal_sim_tests
hal_sim_tests_SRCS := test/TestMain.cpp hal/sim/test/ImageSequenceCameraTest.cpp hal/sim/test/PnmFileTest.cpp \
  hal/sim/test/SimCameraTest.cpp
hal_sim_tests_PORTABLE := 1

# The shared file needs a host file system (/tmp); writer and reader run in the one test process.
TEST_SUITES += hal_sim_ring_tests
hal_sim_ring_tests_SRCS := test/TestMain.cpp hal/sim/test/RingFileTest.cpp \
  firmware/main/test/SimCameraOptionTest.cpp firmware/main/Options.cpp
