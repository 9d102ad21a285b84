# sim/world: what flies in the simulator besides the ally (enemy quadcopters on scripted
# trajectories, birds) and the frame conventions. Host-only simulator code: it goes into
# SIM_SRCS (the simulator archive), never into the onboard libraries.
ifeq ($(TARGET),host)
SIM_WORLD_SRCS := sim/world/Trajectory.cpp sim/world/EnemyUav.cpp sim/world/Bird.cpp sim/world/World.cpp
SIM_SRCS += $(SIM_WORLD_SRCS)
$(patsubst %.cpp,$(BUILD)/obj/%.o,$(SIM_WORLD_SRCS)): FLAGS = $(BACKEND_FLAGS)

TEST_SUITES += sim_world_tests
sim_world_tests_SRCS := test/TestMain.cpp sim/world/test/TrajectoryTest.cpp \
  sim/world/test/EnemyUavTest.cpp sim/world/test/FramesBirdTest.cpp sim/world/test/DrawsTest.cpp
# Until mk/ archives SIM_SRCS into $(BUILD)/libkestrel_sim.a (and sets SIM_LIB), the suite
# compiles the simulator sources it needs itself.
ifndef SIM_LIB
sim_world_tests_SRCS += $(SIM_WORLD_SRCS)
endif
endif
