# sim/render: the ally's camera in the simulator (Pi Camera V2 geometry): sky, clouds, sun and
# textured ground traced per pixel, enemies and birds as shaded meshes, camera effects, ground
# truth. Host-only simulator code on OpenCV: it goes into SIM_SRCS, never the onboard libraries.
ifeq ($(TARGET),host)
SIM_RENDER_SRCS := sim/render/Appearance.cpp sim/render/Texture.cpp sim/render/GroundTexture.cpp \
  sim/render/Background.cpp sim/render/Mesh.cpp sim/render/MeshPainter.cpp sim/render/Effects.cpp \
  sim/render/Renderer.cpp sim/render/YoloLabel.cpp
SIM_SRCS += $(SIM_RENDER_SRCS)
SIM_RENDER_CV_INC := -isystem /usr/include/opencv4
SIM_RENDER_CV_LIBS := -lopencv_imgcodecs -lopencv_imgproc -lopencv_core

SIM_RENDER_TEST_SRCS := sim/render/test/ProjectionTest.cpp sim/render/test/GroundTruthTest.cpp \
  sim/render/test/ImageTest.cpp sim/render/test/MeshTest.cpp sim/render/test/OpenCvWarmUp.cpp
SIM_RENDER_TOOL_SRCS := sim/render/bench/RenderBench.cpp sim/render/tools/RenderShots.cpp
# (rules.mk's obj function is defined after the fragments are read, hence the patsubst.)
$(patsubst %.cpp,$(BUILD)/obj/%.o,$(SIM_RENDER_SRCS)): FLAGS = $(BACKEND_FLAGS) $(SIM_RENDER_CV_INC)
$(patsubst %.cpp,$(BUILD)/obj/%.o,$(SIM_RENDER_TEST_SRCS) $(SIM_RENDER_TOOL_SRCS)): FLAGS = $(TEST_FLAGS) $(SIM_RENDER_CV_INC)

TEST_SUITES += sim_render_tests
sim_render_tests_SRCS = test/TestMain.cpp $(SIM_RENDER_TEST_SRCS)
sim_render_tests_LDFLAGS := $(SIM_RENDER_CV_LIBS)

PROGRAMS += kestrel-render-bench kestrel-render-shots
kestrel-render-bench_SRCS = sim/render/bench/RenderBench.cpp
kestrel-render-bench_LDLIBS := $(SIM_RENDER_CV_LIBS)
kestrel-render-shots_SRCS = sim/render/tools/RenderShots.cpp
kestrel-render-shots_LDLIBS := $(SIM_RENDER_CV_LIBS)

# Until mk/ archives SIM_SRCS into $(BUILD)/libkestrel_sim.a (and sets SIM_LIB), the suite and
# the programs compile the simulator sources they need themselves.
ifndef SIM_LIB
sim_render_tests_SRCS += $(SIM_RENDER_SRCS) $(SIM_WORLD_SRCS)
kestrel-render-bench_SRCS += $(SIM_RENDER_SRCS) $(SIM_WORLD_SRCS)
kestrel-render-shots_SRCS += $(SIM_RENDER_SRCS) $(SIM_WORLD_SRCS)
endif
endif
