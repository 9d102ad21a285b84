# tools/calibrate/: fits the range law (the class size table, or the paper's piecewise depth law)
# to labelled (box, true range) pairs and writes the .params file the firmware loads.
#   make calibrate        pairs from simulator ground truth, the fit, then the check of its ranging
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
