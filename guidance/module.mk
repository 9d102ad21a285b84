# guidance/: frames, target positioning, the tracker, the guidance laws (paper and corrected),
# safety limits and the mode manager. Pure logic on Eigen fixed-size types; no HAL, no MAVLink.
CORE_SRCS += guidance/ParamTable.cpp guidance/Frames.cpp guidance/CameraModel.cpp \
  guidance/TargetPositioning.cpp guidance/Tracker.cpp guidance/GuidanceLaw.cpp \
  guidance/SafetyLimits.cpp guidance/ModeTypes.cpp guidance/ModeManager.cpp \
  guidance/ModeManagerStates.cpp guidance/Pipeline.cpp

TEST_SUITES += guidance_tests
guidance_tests_SRCS := test/TestMain.cpp guidance/test/PaperErrorsTest.cpp \
  guidance/test/PositioningTest.cpp guidance/test/TrackerTest.cpp \
  guidance/test/ClosedLoopTest.cpp guidance/test/SafetyLimitsTest.cpp \
  guidance/test/ModeManagerTest.cpp guidance/test/ModeManagerEncounterTest.cpp guidance/test/ParamsTest.cpp guidance/test/PipelineTest.cpp \
  guidance/test/FramesTest.cpp guidance/test/EngagementTest.cpp
guidance_tests_PORTABLE := 1
