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

# $(1): suite name. The suite's module.mk sets $(1)_SRCS, optionally $(1)_LDFLAGS and
# $(1)_PORTABLE := 1 when it needs nothing of the host (runs under qemu for cross-test).
define SUITE_template
$(1)_OBJS := $$(call obj,$$($(1)_SRCS))
$(BUILD)/test/$(1): $$($(1)_OBJS) $$(LINK_LIBS)
	@mkdir -p $$(@D)
	@echo "  LD      $$@"
	@$$(CXX) $$(LDFLAGS_ALL) -o $$@ $$($(1)_OBJS) $$($(1)_LDFLAGS) $$(LINK_LIBS) $$(CPPUTEST_LIBS) $$(LDLIBS_ALL)
endef
$(foreach s,$(TEST_SUITES),$(eval $(call SUITE_template,$(s))))

# $(1): program name; $(1)_SRCS its own sources (main and edges), $(1)_LDLIBS extra libraries.
define PROGRAM_template
$(1)_OBJS := $$(call obj,$$($(1)_SRCS))
$(BUILD)/$(1): $$($(1)_OBJS) $$(LINK_LIBS)
	@mkdir -p $$(@D)
	@echo "  LD      $$@"
	@$$(CXX) $$(LDFLAGS_ALL) -o $$@ $$($(1)_OBJS) $$(LINK_LIBS) $$($(1)_LDLIBS) $$(LDLIBS_ALL)
endef
$(foreach p,$(PROGRAMS),$(eval $(call PROGRAM_template,$(p))))

ALL_SUITE_BINS := $(addprefix $(BUILD)/test/,$(TEST_SUITES))
PORTABLE_SUITE_BINS := $(addprefix $(BUILD)/test/,$(foreach s,$(TEST_SUITES),$(if $($(s)_PORTABLE),$(s))))
ALL_PROGRAM_BINS := $(addprefix $(BUILD)/,$(PROGRAMS))

-include $(shell find $(BUILD)/obj -name '*.d' 2>/dev/null)
