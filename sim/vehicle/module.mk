# sim/vehicle: PX4 as seen over MAVLink (commander, offboard rules, mission, telemetry) on a
# multirotor model. Host only, like all of sim/.
ifeq ($(TARGET),host)
SIM_SRCS += sim/vehicle/Multirotor.cpp sim/vehicle/Px4Modes.cpp sim/vehicle/Px4Vehicle.cpp \
  sim/vehicle/Px4VehicleMavlink.cpp sim/vehicle/Px4Telemetry.cpp

TEST_SUITES += sim_vehicle_tests
sim_vehicle_tests_SIM := 1
sim_vehicle_tests_SRCS := test/TestMain.cpp sim/vehicle/test/Px4ModesTest.cpp \
  sim/vehicle/test/MultirotorTest.cpp sim/vehicle/test/Px4VehicleTest.cpp
endif
