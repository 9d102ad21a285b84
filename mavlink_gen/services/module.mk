# mavlink_gen/services: link services on the codec (autopilot heartbeat tracking, vehicle state,
# command client, the messages kestrel originates). Core logic: time comes in as values.
CORE_SRCS += mavlink_gen/services/AutopilotTracker.cpp mavlink_gen/services/VehicleState.cpp \
  mavlink_gen/services/CommandClient.cpp

TEST_SUITES += mavlink_services_tests
mavlink_services_tests_SRCS := test/TestMain.cpp mavlink_gen/services/test/AutopilotTrackerTest.cpp \
  mavlink_gen/services/test/CommandClientTest.cpp
mavlink_services_tests_PORTABLE := 1
