# hal/test: one list of behaviours per HAL interface (the *Contract.cpp files), run against every
# backend that works on this machine (the *ContractTest.cpp files hold one rig per backend).
# It uses the host's ptys, sockets and clock, which qemu-user passes through, so it runs under
# cross-test too (checked on armhf).
TEST_SUITES += hal_contract_tests
hal_contract_tests_SRCS := test/TestMain.cpp hal/test/SerialContract.cpp hal/test/ClockContract.cpp \
  hal/test/CameraContract.cpp hal/test/UdpContract.cpp hal/test/SerialContractTest.cpp \
  hal/test/ClockContractTest.cpp hal/test/CameraContractTest.cpp hal/test/UdpContractTest.cpp \
  hal/linux/test/FakeV4l2Device.cpp
hal_contract_tests_PORTABLE := 1
