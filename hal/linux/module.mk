# hal/linux: the onboard backends (monotonic clock, termios serial and pty pair, UDP, V4L2 camera).
BACKEND_SRCS += hal/linux/MonotonicClock.cpp hal/linux/TermiosSerial.cpp hal/linux/PtyPair.cpp \
  hal/linux/UdpLink.cpp hal/linux/PosixV4l2Device.cpp hal/linux/V4l2Format.cpp hal/linux/V4l2Camera.cpp

# Needs the host's ptys, sockets and signals.
TEST_SUITES += hal_linux_tests
hal_linux_tests_SRCS := test/TestMain.cpp hal/linux/test/MonotonicClockTest.cpp \
  hal/linux/test/TermiosSerialTest.cpp hal/linux/test/UdpLinkTest.cpp

# The V4L2 camera against a fake driver: pure logic, so it also runs under qemu.
TEST_SUITES += hal_v4l2_tests
hal_v4l2_tests_SRCS := test/TestMain.cpp hal/linux/test/FakeV4l2Device.cpp \
  hal/linux/test/V4l2FormatTest.cpp hal/linux/test/V4l2CameraTest.cpp
hal_v4l2_tests_PORTABLE := 1

# Bench bring-up tool: checks a camera or a serial port with these backends on the Pi.
PROGRAMS += kestrel-hal-probe
kestrel-hal-probe_SRCS := hal/linux/probe/HalProbeMain.cpp
