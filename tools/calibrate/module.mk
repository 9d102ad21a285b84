# tools/calibrate/: fits the range law (the class size table, or the paper's piecewise depth law)
# to labelled (box, true range) pairs and writes the .params file the firmware loads.
#   make calibrate        pairs from simulator ground truth, the fit, then the check of its ranging:
#                         on the fitted pairs (the oracle's 1 px jitter), on exact ground-truth
#                         boxes, and on exact boxes of enemies at any heading
#   CALIBRATE_PAIRS=FILE  fit the user's own recordings instead (same CSV, see calibrate.py)
ifeq ($(TARGET),host)
# kestrel-sim --dump-ranging N: the pairs, from the simulator's ground-truth boxes.
SIM_SRCS += sim/scenario/RangingDump.cpp

# Ranges every pair through guidance's own positioning with a .params file: the error figures.
PROGRAMS += kestrel-range-check
kestrel-range-check_SRCS := tools/calibrate/RangeCheck.cpp tools/calibrate/RangePairs.cpp

# The fit on synthetic pairs, bad CSVs, and the written file loaded through the firmware's path.
TEST_SUITES += calibrate_tests
calibrate_tests_SRCS := test/TestMain.cpp tools/calibrate/test/CalibrateTest.cpp tools/calibrate/RangePairs.cpp
calibrate_tests_SIM := 1
endif

CALIBRATE_PAIRS ?=
CALIBRATE_COUNT ?= 20000
CALIBRATE_OUT ?= build/calibrate
.PHONY: calibrate
calibrate: $(BUILD)/kestrel-sim $(BUILD)/kestrel-range-check
	@mkdir -p $(CALIBRATE_OUT)
	@if [ -z "$(CALIBRATE_PAIRS)" ]; then $(BUILD)/kestrel-sim --dump-ranging $(CALIBRATE_COUNT) --out $(CALIBRATE_OUT); fi
	/usr/bin/python3 tools/calibrate/calibrate.py $(or $(CALIBRATE_PAIRS),$(CALIBRATE_OUT)/ranging.csv) \
	  --out $(CALIBRATE_OUT)/kestrel.params
	$(BUILD)/kestrel-range-check $(or $(CALIBRATE_PAIRS),$(CALIBRATE_OUT)/ranging.csv) --params $(CALIBRATE_OUT)/kestrel.params \
	  $(if $(CALIBRATE_PAIRS),,--tracks $(CALIBRATE_OUT)/ranging_tracks.csv)
	@if [ -z "$(CALIBRATE_PAIRS)" ]; then \
	  echo "== the same law on the simulator's exact ground-truth boxes (no detector jitter):"; \
	  $(BUILD)/kestrel-sim --dump-ranging $(CALIBRATE_COUNT) --ranging-jitter 0 --seed 2 --out $(CALIBRATE_OUT)/exact >/dev/null && \
	  $(BUILD)/kestrel-range-check $(CALIBRATE_OUT)/exact/ranging.csv --params $(CALIBRATE_OUT)/kestrel.params \
	    --tracks $(CALIBRATE_OUT)/exact/ranging_tracks.csv && \
	  echo "== exact boxes, the enemy at any heading (a quad seen diagonally is wider than its span):" && \
	  $(BUILD)/kestrel-sim --dump-ranging $(CALIBRATE_COUNT) --ranging-jitter 0 --ranging-any-heading --seed 3 \
	    --out $(CALIBRATE_OUT)/any_heading >/dev/null && \
	  $(BUILD)/kestrel-range-check $(CALIBRATE_OUT)/any_heading/ranging.csv --params $(CALIBRATE_OUT)/kestrel.params; \
	fi
