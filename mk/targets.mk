# SPDX-License-Identifier: MIT
# User-facing goals. run and test depend on deps so a fresh Debian 12 machine needs nothing else.

.PHONY: all deps deps-cross test tests run suite cross cross-test portable-tests check budget \
        timing-report clean

all: $(CORE_LIB) $(BACKEND_LIB) $(ALL_PROGRAM_BINS) $(ALL_SUITE_BINS)

deps:
	@bash tools/deps.sh host

deps-cross:
	@bash tools/deps.sh cross

tests: $(ALL_SUITE_BINS)

test: deps
	@$(MAKE) --no-print-directory tests
	@bash test/run_tests.sh "" $(ALL_SUITE_BINS) $(PY_TEST_SCRIPTS)

# The main job on a host: fly the default scenario in the simulator, firmware in the loop.
# The firmware's own int8 detector on the rendered frames (RUN_DETECTOR=oracle: ground truth).
RUN_SCENARIO ?= sim/scenarios/demo_avoid_then_capture.yaml
RUN_OUT ?= build/run
RUN_DETECTOR ?= vision
run: deps
	@$(MAKE) --no-print-directory build/host/kestrel-sim build/host/kestrel
	@build/host/kestrel-sim --scenario $(RUN_SCENARIO) --out $(RUN_OUT) --detector $(RUN_DETECTOR); status=$$?; \
	  [ $$status -le 1 ] || exit $$status; \
	  echo "== metrics ($(RUN_OUT)/metrics.json)"; cat $(RUN_OUT)/metrics.json; \
	  echo "video: $(RUN_OUT)/run.avi"; echo "plot:  $(RUN_OUT)/trajectory.png"; \
	  echo "tlog:  $(RUN_OUT)/telemetry.tlog (QGroundControl: Analyze > Log Replay)"; \
	  [ $$status -eq 0 ] || echo "run: the scenario missed expectations (listed above); the outputs are complete"

# Every scenario in sim/scenarios; a table, non-zero if one misses. DETECTOR=vision flies them on
# the firmware's own detector and rendered frames (about a minute of CPU per scenario).
PROFILE ?= corrected
DETECTOR ?= oracle
SUITE_OUT ?= build/suite-$(PROFILE)$(if $(filter vision,$(DETECTOR)),-vision)
suite: deps
	@$(MAKE) --no-print-directory build/host/kestrel-sim
	build/host/kestrel-sim --suite sim/scenarios --out $(SUITE_OUT) --profile $(PROFILE) --no-video \
	  --detector $(DETECTOR)

cross: deps-cross
	@$(MAKE) --no-print-directory TARGET=$(ARCH) build/$(ARCH)/kestrel
	@file build/$(ARCH)/kestrel

portable-tests: $(PORTABLE_SUITE_BINS)

cross-test: deps-cross
	@$(MAKE) --no-print-directory TARGET=$(ARCH) portable-tests
	@$(MAKE) --no-print-directory TARGET=$(ARCH) run-portable-tests

.PHONY: run-portable-tests
run-portable-tests:
	@bash test/run_tests.sh "$(EMULATOR)" $(PORTABLE_SUITE_BINS)

clean:
	rm -rf build

# Core = common/, firmware/ (less its composition roots in main/), vision/, guidance/,
# mavlink_gen/ and the hal interfaces; tests, fuzzers, benches and tools are edges.
CORE_DIRS := common firmware vision guidance mavlink_gen
CORE_HEADERS = $(shell find $(CORE_DIRS) -name '*.hpp' -not -path '*/test/*' -not -path '*/fuzz/*' \
  -not -path '*/bench/*' -not -path 'firmware/main/*' 2>/dev/null) $(wildcard hal/*.hpp) \
  $(shell find $(BUILD)/gen -name '*.hpp' 2>/dev/null)

check: deps
	@$(MAKE) --no-print-directory $(BUILD)/test/no_heap_tests $(CORE_LIB)
	@pass=0; fail=0; \
	step() { local what=$$1; shift; echo "== $$what"; if "$$@"; then pass=$$((pass+1)); else fail=$$((fail+1)); echo "   ^ FAILED: $$what"; fi; }; \
	step "no heap after init" bash test/run_tests.sh "" $(BUILD)/test/no_heap_tests; \
	step "banned constructs in the core" /usr/bin/python3 test/checks/banned_constructs.py $(CORE_SRCS) $(CORE_HEADERS); \
	step "link check of the core archive" bash test/checks/link_check.sh $(NM) $(CORE_LIB); \
	step "the checkers fail on violations" bash test/checks/self_test.sh $(CXX) $(NM) $(BUILD)/checks; \
	echo "check: $$pass passed, $$fail failed"; [ $$fail -eq 0 ]

# The executive measured for real: the host build of kestrel against kestrel-sim --realtime over
# UDP (PX4 SITL's ports), so every task does its actual work, on the monotonic clock.
TIMING_SECONDS ?= 30
TIMING_SCENARIO ?= sim/scenarios/headon_08mps.yaml
timing-report: deps
	@$(MAKE) --no-print-directory build/host/kestrel build/host/kestrel-sim
	@mkdir -p docs/timing build/timing-run
	@build/host/kestrel --mavlink udpin:14540 --detections udpin:14600 --duration-s $(TIMING_SECONDS) \
	  --timing-report docs/timing/report.md --timing 2>build/timing-run/kestrel.log & pid=$$!; \
	  sleep 0.3; build/host/kestrel-sim --realtime --scenario $(TIMING_SCENARIO) --out build/timing-run --no-video \
	  >build/timing-run/sim.log; wait $$pid
	/usr/bin/python3 tools/timing/plot_jitter.py docs/timing/report.md.jitter.csv docs/timing/jitter.png
	@rm -f docs/timing/report.md.jitter.csv
	@echo "timing-report: docs/timing/report.md and docs/timing/jitter.png"

budget: deps deps-cross
	@$(MAKE) --no-print-directory TARGET=host build/host/kestrel
	@$(MAKE) --no-print-directory TARGET=armhf build/armhf/kestrel
	@echo "== sections of the onboard binary (bytes)"
	@printf '%-8s %10s %10s %10s %10s\n' target .text .rodata .data .bss
	@for t in host armhf; do \
	  tool=size; [ $$t = armhf ] && tool=arm-linux-gnueabihf-size; \
	  $$tool -A build/$$t/kestrel | awk -v t=$$t '$$1==".text"{x=$$2} $$1==".rodata"{r=$$2} $$1==".data"{d=$$2} $$1==".bss"{b=$$2} \
	    END{printf "%-8s %10d %10d %10d %10d\n", t, x, r, d, b}'; \
	done
	@echo "(.rodata holds the embedded default model; .bss the App: frame buffer, inference arena, queues)"
	@$(MAKE) --no-print-directory TARGET=host build/host/kestrel-sim
	@echo "== static pools after the default scenario (firmware in the loop)"
	@build/host/kestrel-sim --scenario $(RUN_SCENARIO) --out build/budget --no-video --budget | sed -n '/^pool/,$$p'
	@echo "== static pools after a 5 s run of the onboard binary on fake HAL"
	@build/host/kestrel --mavlink fake --camera fake --duration-s 5 --budget 2>/dev/null
