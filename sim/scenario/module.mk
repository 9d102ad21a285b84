# sim/scenario: scenario files (YAML), the lockstep runner, oracle detector, metrics, outputs,
# and the kestrel-sim program. Host only.
ifeq ($(TARGET),host)
SIM_SRCS += sim/scenario/ScenarioLoader.cpp sim/scenario/WorldBuilder.cpp sim/scenario/GroundTruth.cpp \
  sim/scenario/Oracle.cpp sim/scenario/Metrics.cpp sim/scenario/Recorder.cpp sim/scenario/Expectations.cpp \
  sim/scenario/TrajectoryPlot.cpp sim/scenario/VideoRecorder.cpp sim/scenario/Simulation.cpp \
  sim/scenario/InProcessFirmware.cpp sim/scenario/RealtimeFirmware.cpp sim/scenario/DatasetDump.cpp \
  sim/scenario/CameraFeed.cpp sim/scenario/Folders.cpp sim/scenario/FrameRecipe.cpp sim/scenario/VisionScore.cpp sim/scenario/ExternalVehicle.cpp sim/scenario/ExternalRun.cpp

PROGRAMS += kestrel-sim
kestrel-sim_SIM := 1
kestrel-sim_SRCS := sim/scenario/main_sim.cpp
endif

ifeq ($(TARGET),host)
TEST_SUITES += sim_scenario_tests
sim_scenario_tests_SIM := 1
sim_scenario_tests_SRCS := test/SimTestMain.cpp sim/scenario/test/ScenarioTest.cpp sim/scenario/test/FoldersTest.cpp \
  sim/scenario/test/FrameRecipeTest.cpp sim/scenario/test/EncounterLookTest.cpp
endif

# --detector vision: rendered frames through the sim camera into the App's own detector.
ifeq ($(TARGET),host)
TEST_SUITES += sim_vision_tests
sim_vision_tests_SIM := 1
sim_vision_tests_SRCS := test/SimTestMain.cpp sim/scenario/test/VisionTest.cpp
endif

# --vehicle external: the simulator's own PX4 model plays the real autopilot in the test process.
ifeq ($(TARGET),host)
TEST_SUITES += sim_external_tests
sim_external_tests_SIM := 1
sim_external_tests_SRCS := test/SimTestMain.cpp sim/scenario/test/ExternalVehicleTest.cpp
endif
