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
  mavlink_gen/services/test/StatusTextTest.cpp mavlink_gen/services/test/RouterTest.cpp \
  mavlink_gen/services/test/GcsSessionTest.cpp
mavlink_services2_tests_PORTABLE := 1

# The no-heap proof for these services: the allocator is wrapped (x86-64 symbol names, so host
# only) and must see no call between arm and disarm. Reuses test/no_heap's counting wrappers.
SERVICES_NO_HEAP_WRAPS := malloc calloc realloc free _Znwm _Znam _ZnwmRKSt9nothrow_t _ZnamRKSt9nothrow_t \
  _ZdlPv _ZdaPv _ZdlPvm _ZdaPvm
TEST_SUITES += mavlink_services_noheap_tests
mavlink_services_noheap_tests_SRCS := test/no_heap/NoHeapMain.cpp test/no_heap/HeapGuard.cpp \
  mavlink_gen/services/test/NoHeapServicesTest.cpp
mavlink_services_noheap_tests_LDFLAGS := $(foreach s,$(SERVICES_NO_HEAP_WRAPS),-Wl,--wrap=$(s))
