# hal/test: one list of behaviours per HAL interface (the *Contract.cpp files), run against every
# backend that works on this machine (the *ContractTest.cpp files hold one rig per backend).
# Uses the host's ptys, sockets and clock, so it is not marked portable.
TEST_SUITES += hal_contract_tests
hal_contract_tests_SRCS := test/TestMain.cpp hal/test/SerialContract.cpp hal/test/ClockContract.cpp \
  hal/test/CameraContract.cpp hal/test/UdpContract.cpp hal/test/SerialContractTest.cpp \
  hal/test/ClockContractTest.cpp hal/test/CameraContractTest.cpp hal/test/UdpContractTest.cpp \
  hal/linux/test/FakeV4l2Device.cpp
