# tools/train + tools/eval: the detector made again (make model) and scored (make eval).
# Host only; Python on Debian's PyTorch (make deps). The data live under build/, never in git;
# drone-real-a is used when ../shared/datasets/drone-real-a exists.
MODEL_DATA ?= build/data/synth
MODEL_COUNT ?= 20000
# The synthetic dump's seed, and training's (data order, augmentation, initialisation). Training
# seeds draw models that lie a point apart in mAP and more in flight; the committed model is
# seed 3's draw on seed 1's dump (docs/detector.md, "Three draws of the recipe").
MODEL_DATA_SEED ?= 1
MODEL_SEED ?= 3
MODEL_STEPS ?= 4000
MODEL_OUT ?= build/model
MODEL_NAME := kestrel-drone
REAL_DATA ?= ../shared/datasets/drone-real-a
# A recipe list of frames where flown runs' detector put a box on nothing or missed a drone
# (tools/eval/flight.py --mine), rendered into MINED_DATA and trained on with the synthetic
# frames; empty: none.
MODEL_MINED ?=
MINED_DATA ?= build/data/mined
# A final.pt to fine-tune instead of training from scratch (fresh optimiser and schedule; its
# anchors stay); drone-real-a's share of each batch; the peak learning rate.
MODEL_INIT ?=
MODEL_REAL_FRACTION ?= 0.25
MODEL_LR ?= 3e-3
MODEL_FINE_BLOCKS ?= 2
# 1: the stride-8 features, projected and doubled, join the stride-4 head's (docs/detector.md,
# "A top-down path into the stride-4 head"); 0: the network before.
MODEL_TOP_DOWN ?= 1
# The share of training frames cropped from the frame at MODEL_EXPORT_INPUT (tools/train/data.py).
MODEL_DEPLOY_CROPS ?= 0.5
# The share cropped from the frame at its own size, as the target window shows the camera's pixels.
MODEL_NATIVE_CROPS ?= 0
# The IoU of shapes an anchor needs to join a box's best three in the matching (loss.match); 0: any.
MODEL_TOPK_SHAPE ?= 0
# The weight of the GIoU loss of the decoded boxes, added to the offsets' smooth L1 (loss.multibox); 0: none.
MODEL_IOU_LOSS ?= 0
# The share of each inner tensor's calibration values left out of its int8 range at each end
# (export.Calibration); 0: the whole range, min to max.
MODEL_CALIBRATION_TAIL ?= 0
# The input the exported blob runs at (height x width); it trains at 240x320 either way. 336x448
# finds distant drones the 320x240 export misses, and distant birds too (docs/detector.md,
# "Input size").
MODEL_EXPORT_INPUT ?= 336x448
EVAL_MODEL ?= models/$(MODEL_NAME).kmodel
EVAL_OUT ?= build/eval
# 8,000 frames over 1-40 m: 410 to a 2 m bin, so a bin's recall near 0.9 is known to +-3 points
# (95 %). At 1,600 (82 a bin) it was +-7, too wide to tell a 0.9 target met from missed.
EVAL_SWEEP_FRAMES ?= 8000
EVAL_SWEEP ?= build/data/sweep-$(EVAL_SWEEP_FRAMES)
# The drone as a collision course first shows it (level with a cruising camera, 10-40 m): the
# first detection, which EVAL_SWEEP's random looks do not measure (docs/detector.md).
EVAL_ENCOUNTER_FRAMES ?= 3000
EVAL_ENCOUNTER ?= build/data/sweep-encounter-$(EVAL_ENCOUNTER_FRAMES)
# The score a box needs to count; guidance tracks boxes over CONF_MIN (0.7), leads from 0.5.
EVAL_THRESHOLD ?= 0.5
# The target window's scale (DET_WIN_ZOOM): 1, the camera's own pixels, as the firmware's default.
EVAL_WINDOW_ZOOM ?= 1
TRAIN_ENV := OMP_WAIT_POLICY=PASSIVE
# The pipeline's own logic (labels, matching, augmentation, false-alarm counts), run by make test.
PY_TEST_SCRIPTS += tools/train/test/train_tests.py

.PHONY: model model-install eval

$(MODEL_DATA)/test.txt:
	@$(MAKE) --no-print-directory build/host/kestrel-sim
	build/host/kestrel-sim --dump-dataset $(MODEL_COUNT) --out $(MODEL_DATA) --seed $(MODEL_DATA_SEED)

$(EVAL_SWEEP)/sweep.csv:
	@$(MAKE) --no-print-directory build/host/kestrel-range-sweep
	build/host/kestrel-range-sweep --out $(EVAL_SWEEP) --count $(EVAL_SWEEP_FRAMES)

$(EVAL_ENCOUNTER)/sweep.csv:
	@$(MAKE) --no-print-directory build/host/kestrel-range-sweep
	build/host/kestrel-range-sweep --out $(EVAL_ENCOUNTER) --count $(EVAL_ENCOUNTER_FRAMES) --min-m 10 --max-m 40 --look encounter

$(MINED_DATA)/train.txt: $(MODEL_MINED)
	@$(MAKE) --no-print-directory build/host/kestrel-sim
	rm -rf $(MINED_DATA)
	build/host/kestrel-sim --render-frames $(MODEL_MINED) --out $(MINED_DATA)

# Retrains from scratch (or resumes from $(MODEL_OUT)/checkpoint.pt) and exports the blob, the
# ONNX twin and the manifest into $(MODEL_OUT); make model-install copies them into models/.
model: deps $(MODEL_DATA)/test.txt $(if $(MODEL_MINED),$(MINED_DATA)/train.txt)
	$(TRAIN_ENV) /usr/bin/python3 tools/train/train.py --synthetic $(MODEL_DATA) --real $(REAL_DATA) \
	  $(if $(MODEL_MINED),--mined $(MINED_DATA)) $(if $(MODEL_INIT),--init $(MODEL_INIT)) \
	  --real-fraction $(MODEL_REAL_FRACTION) --deploy-crops $(MODEL_DEPLOY_CROPS) --native-crops $(MODEL_NATIVE_CROPS) \
	  --topk-shape $(MODEL_TOPK_SHAPE) --iou-loss $(MODEL_IOU_LOSS) --calibration-tail $(MODEL_CALIBRATION_TAIL) \
	  --lr $(MODEL_LR) --fine-blocks $(MODEL_FINE_BLOCKS) --top-down $(MODEL_TOP_DOWN) \
	  --export-input $(MODEL_EXPORT_INPUT) --out $(MODEL_OUT) --steps $(MODEL_STEPS) --seed $(MODEL_SEED) --resume

model-install:
	@test -f $(MODEL_OUT)/$(MODEL_NAME).kmodel || { echo "model-install: run make model first"; exit 1; }
	cp $(MODEL_OUT)/$(MODEL_NAME).kmodel $(MODEL_OUT)/$(MODEL_NAME).onnx $(MODEL_OUT)/$(MODEL_NAME).manifest.json models/
	@echo "model-install: now run make eval EVAL_UPDATE=1 and make golden, re-pin kGoldenOutputCrc in vision/test/DefaultModelTest.cpp (make test prints the new value), then commit models/"

EVAL_UPDATE ?=
eval: deps $(MODEL_DATA)/test.txt $(EVAL_SWEEP)/sweep.csv $(EVAL_ENCOUNTER)/sweep.csv
	@$(MAKE) --no-print-directory build/host/kestrel-detect
	/usr/bin/python3 tools/eval/eval.py --model $(EVAL_MODEL) --detect build/host/kestrel-detect \
	  --out $(EVAL_OUT) --synthetic $(MODEL_DATA) --real $(REAL_DATA) --sweep $(EVAL_SWEEP) \
	  --encounter-sweep $(EVAL_ENCOUNTER) --threshold $(EVAL_THRESHOLD) --window-zoom $(EVAL_WINDOW_ZOOM) \
	  $(if $(EVAL_UPDATE),--update-manifest)
