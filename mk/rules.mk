# SPDX-License-Identifier: MIT
# Pattern rules and the per-suite / per-program templates. Objects mirror the source tree under
# $(BUILD)/obj; -MMD -MP dependency files make header edits rebuild exactly what includes them.
obj = $(patsubst %.cpp,$(BUILD)/obj/%.o,$(1))

CORE_OBJS := $(call obj,$(CORE_SRCS))
BACKEND_OBJS := $(call obj,$(BACKEND_SRCS))
CORE_LIB := $(BUILD)/libkestrel_core.a
BACKEND_LIB := $(BUILD)/libkestrel_hal.a

# Tests and tools compile with TEST_FLAGS unless their list says otherwise.
FLAGS = $(TEST_FLAGS)
$(CORE_OBJS): FLAGS = $(CORE_FLAGS)
$(BACKEND_OBJS): FLAGS = $(BACKEND_FLAGS)

$(BUILD)/obj/%.o: %.cpp | $(GENERATED)
	@mkdir -p $(@D)
	@echo "  CXX     $<"
	@$(CXX) $(FLAGS) -c $< -o $@

$(CORE_LIB): $(CORE_OBJS)
	@mkdir -p $(@D)
	@echo "  AR      $@"
	@rm -f $@ && $(AR) rcs $@ $^

$(BACKEND_LIB): $(BACKEND_OBJS)
	@mkdir -p $(@D)
	@echo "  AR      $@"
	@rm -f $@ && $(AR) rcs $@ $^

LINK_LIBS := $(BACKEND_LIB) $(CORE_LIB)

# The simulator (host only) is an edge with OpenCV and yaml-cpp; it has its own archive so the
# onboard binary never links them. Suites and programs that set name_SIM := 1 link it.
SIM_OBJS := $(call obj,$(SIM_SRCS))
SIM_LIB := $(BUILD)/libkestrel_sim.a
SIM_CFLAGS := -isystem /usr/include/opencv4
SIM_LDLIBS := -lopencv_imgcodecs -lopencv_imgproc -lopencv_videoio -lopencv_core -lyaml-cpp
$(SIM_OBJS): FLAGS = $(BACKEND_FLAGS) $(SIM_CFLAGS)
# Backends on OpenCV (host only) list themselves in OPENCV_SRCS as well as BACKEND_SRCS.
$(call obj,$(OPENCV_SRCS)): FLAGS = $(BACKEND_FLAGS) $(SIM_CFLAGS)

$(SIM_LIB): $(SIM_OBJS)
	@mkdir -p $(@D)
	@echo "  AR      $@"
	@rm -f $@ && $(AR) rcs $@ $^

sim_libs = $(if $($(1)_SIM),$(SIM_LIB))
sim_ldlibs = $(if $($(1)_SIM),$(SIM_LDLIBS))

# $(1): suite name. The suite's module.mk sets $(1)_SRCS, optionally $(1)_LDFLAGS and
# $(1)_PORTABLE := 1 when it needs nothing of the host (runs under qemu for cross-test).
define SUITE_template
$(1)_OBJS := $$(call obj,$$($(1)_SRCS))
$$(if $$($(1)_SIM),$$($(1)_OBJS)): FLAGS = $$(TEST_FLAGS) $$(SIM_CFLAGS)
$(BUILD)/test/$(1): $$($(1)_OBJS) $$(call sim_libs,$(1)) $$(LINK_LIBS)
	@mkdir -p $$(@D)
	@echo "  LD      $$@"
	@$$(CXX) $$(LDFLAGS_ALL) -o $$@ $$($(1)_OBJS) $$($(1)_LDFLAGS) $$(call sim_libs,$(1)) $$(LINK_LIBS) $$(CPPUTEST_LIBS) $$(call sim_ldlibs,$(1)) $$(LDLIBS_ALL)
endef
$(foreach s,$(TEST_SUITES),$(eval $(call SUITE_template,$(s))))

# $(1): program name; $(1)_SRCS its own sources (main and edges), $(1)_LDLIBS extra libraries.
define PROGRAM_template
$(1)_OBJS := $$(call obj,$$($(1)_SRCS))
$$(if $$($(1)_SIM),$$($(1)_OBJS)): FLAGS = $$(BACKEND_FLAGS) $$(SIM_CFLAGS)
$(BUILD)/$(1): $$($(1)_OBJS) $$(call sim_libs,$(1)) $$(LINK_LIBS)
	@mkdir -p $$(@D)
	@echo "  LD      $$@"
	@$$(CXX) $$(LDFLAGS_ALL) -o $$@ $$($(1)_OBJS) $$(call sim_libs,$(1)) $$(LINK_LIBS) $$($(1)_LDLIBS) $$(call sim_ldlibs,$(1)) $$(LDLIBS_ALL)
endef
$(foreach p,$(PROGRAMS),$(eval $(call PROGRAM_template,$(p))))

ALL_SUITE_BINS := $(addprefix $(BUILD)/test/,$(TEST_SUITES))
PORTABLE_SUITE_BINS := $(addprefix $(BUILD)/test/,$(foreach s,$(TEST_SUITES),$(if $($(s)_PORTABLE),$(s))))
ALL_PROGRAM_BINS := $(addprefix $(BUILD)/,$(PROGRAMS))

-include $(shell find $(BUILD)/obj -name '*.d' 2>/dev/null)
