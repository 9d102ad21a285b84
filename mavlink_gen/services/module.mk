# mavlink_gen/services: link services on the codec (autopilot heartbeat tracking, vehicle state,
# command client, the messages kestrel originates, parameter server, STATUSTEXT, routing).
# Core logic: time comes in as values.
CORE_SRCS += mavlink_gen/services/AutopilotTracker.cpp mavlink_gen/services/VehicleState.cpp \
  mavlink_gen/services/CommandClient.cpp mavlink_gen/services/ParamServer.cpp \
  mavlink_gen/services/StatusText.cpp mavlink_gen/services/Router.cpp

TEST_SUITES += mavlink_services_tests
mavlink_services_tests_SRCS := test/TestMain.cpp mavlink_gen/services/test/AutopilotTrackerTest.cpp \
  mavlink_gen/services/test/CommandClientTest.cpp
mavlink_services_tests_PORTABLE := 1

# Parameter server, STATUSTEXT and router against scripted peers and in-memory links.
TEST_SUITES += mavlink_services2_tests
mavlink_services2_tests_SRCS := test/TestMain.cpp mavlink_gen/services/test/ParamServerTest.cpp \
  mavlink_gen/services/test/StatusTextTest.cpp mavlink_gen/services/test/RouterTest.cpp
mavlink_services2_tests_PORTABLE := 1
