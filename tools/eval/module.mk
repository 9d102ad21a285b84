# tools/eval: the detector's evaluation (make eval): a range sweep of rendered frames, and
# eval.py, which scores the C++ engine's detections (kestrel-detect) against ground truth.
ifeq ($(TARGET),host)
PROGRAMS += kestrel-range-sweep
kestrel-range-sweep_SRCS := tools/eval/RangeSweep.cpp
kestrel-range-sweep_SIM := 1
kestrel-range-sweep_LDLIBS := -lopencv_imgcodecs -lopencv_imgproc -lopencv_core

# The committed default model: sha256 against its manifest, the embedded copy, and the golden
# detections on models/golden/ (make golden rewrites them after make model-install).
TEST_SUITES += model_golden_tests
# (The OpenCV device object is linked directly, as opencv_dnn_tests does: a suite's LDFLAGS come
# before the archives.)
model_golden_tests_SRCS := test/SimTestMain.cpp tools/eval/test/GoldenFramesTest.cpp \
  tools/kestrel-detect/Detector.cpp hal/opencv/OpenCvDnnDevice.cpp
model_golden_tests_LDFLAGS := -lopencv_dnn -lopencv_imgcodecs -lopencv_imgproc -lopencv_core
$(BUILD)/obj/tools/eval/test/GoldenFramesTest.o: TEST_FLAGS += -isystem /usr/include/opencv4

.PHONY: golden
golden: $(BUILD)/test/model_golden_tests
	KESTREL_WRITE_GOLDEN=1 $(BUILD)/test/model_golden_tests
endif
