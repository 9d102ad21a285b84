#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Unit tests of the training and evaluation pipeline's own logic (labels, matching,
augmentation and the crops at the export input, false-alarm counting, the network's padding,
the flight sweep's summary). make test runs this beside the CppUTest suites; its last line
copies CppUTest's summary so test/run_tests.sh counts it the same way."""
import os
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
sys.path.insert(0, os.path.join(HERE, "..", "..", "eval"))
import labels  # noqa: E402


class Labels(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.path = os.path.join(self.dir.name, "a.txt")
        with open(self.path, "w") as f:
            f.write("0 0.5 0.5 0.1 0.1\n1 0.2 0.3 0.04 0.02\n0 0.7 0.7 0.0 0.1\n")

    def tearDown(self):
        self.dir.cleanup()

    def test_drones_only_by_default_and_every_class_when_asked(self):
        drones = labels.read_yolo(self.path)
        self.assertEqual(drones.shape, (1, 4))  # the bird and the zero-width box are not drones
        np.testing.assert_allclose(drones[0], [0.5, 0.5, 0.1, 0.1])
        every = labels.read_yolo(self.path, with_class=True)
        self.assertEqual(every.shape, (2, 5))
        self.assertEqual(list(every[:, 4]), [labels.DRONE, labels.BIRD])

    def test_a_malformed_line_names_the_file_and_line(self):
        with open(self.path, "a") as f:
            f.write("0 0.5 0.5\n")
        with self.assertRaisesRegex(ValueError, r"a\.txt:4"):
            labels.read_yolo(self.path)


class Cache(unittest.TestCase):
    def test_a_class_the_model_lacks_is_no_target_and_only_drones_are_scored(self):
        import data
        from PIL import Image
        with tempfile.TemporaryDirectory() as d:
            os.makedirs(os.path.join(d, "images"))
            os.makedirs(os.path.join(d, "labels"))
            Image.new("RGB", (640, 480), (90, 120, 200)).save(os.path.join(d, "images", "a.jpg"))
            with open(os.path.join(d, "labels", "a.txt"), "w") as f:
                f.write("0 0.5 0.5 0.1 0.1\n1 0.2 0.3 0.04 0.02\n")
            images = [os.path.join(d, "images", "a.jpg")]
            labs = [os.path.join(d, "labels", "a.txt")]
            drone_only = data.Cached(images, labs, os.path.join(d, "cache"), "t1", workers=1, classes=1)
            self.assertEqual(drone_only.objects[0].shape, (1, 5))  # the bird trains as background
            self.assertEqual(drone_only.pixels.shape, (1, 240, 320, 3))
            with_birds = data.Cached(images, labs, os.path.join(d, "cache"), "t2", workers=1, classes=2)
            self.assertEqual(list(with_birds.objects[0][:, 4]), [labels.DRONE, labels.BIRD])
            for c in (drone_only, with_birds):
                self.assertEqual(c.boxes[0].shape, (1, 4))  # evaluation scores the drone alone

    def test_a_picture_written_again_under_the_same_name_is_decoded_again(self):
        import data
        from PIL import Image
        with tempfile.TemporaryDirectory() as d:
            image, label = os.path.join(d, "a.jpg"), os.path.join(d, "a.txt")
            open(label, "w").close()
            Image.new("RGB", (320, 240), (10, 10, 10)).save(image)
            os.utime(image, ns=(1, 1))  # written long ago: the rewrite below is surely later
            first = data.Cached([image], [label], os.path.join(d, "cache"), "m", workers=1)
            self.assertLess(int(first.pixels[0].max()), 40)
            Image.new("RGB", (320, 240), (250, 250, 250)).save(image)
            again = data.Cached([image], [label], os.path.join(d, "cache"), "m", workers=1)
            self.assertGreater(int(again.pixels[0].min()), 200)


class Matching(unittest.TestCase):
    def test_each_box_makes_its_anchors_positive_for_its_own_class(self):
        import torch
        import anchors as anc
        import loss
        # Two anchors on each object, one far from both.
        a = torch.tensor([[0.25, 0.25, 0.1, 0.1], [0.26, 0.25, 0.1, 0.1],
                          [0.75, 0.75, 0.1, 0.1], [0.74, 0.75, 0.1, 0.1], [0.5, 0.1, 0.05, 0.05]])
        gt = torch.tensor([[0.25, 0.25, 0.1, 0.1, labels.DRONE], [0.75, 0.75, 0.1, 0.1, labels.BIRD]])
        lab, tgt = loss.match(gt, a, anc.corners(a))
        self.assertEqual(lab.tolist(), [1, 1, 2, 2, 0])
        self.assertTrue(torch.allclose(tgt[0], torch.zeros(4), atol=1e-5))  # an anchor on the box encodes to 0

    def test_an_empty_frame_is_all_background(self):
        import torch
        import anchors as anc
        import loss
        a = torch.tensor([[0.25, 0.25, 0.1, 0.1], [0.75, 0.75, 0.1, 0.1]])
        lab, _ = loss.match(torch.zeros((0, 5)), a, anc.corners(a))
        self.assertEqual(lab.tolist(), [0, 0])

    def test_with_a_shape_floor_an_anchor_of_another_shape_stays_out_of_the_best_three(self):
        import torch
        import anchors as anc
        import loss
        # A 12 x 6 px drone on a 320 x 240 input and, on its centre, an 18.2 x 12 px anchor
        # (IoU 0.33), an 11.9 x 8.1 px one (0.74), a 7.8 x 5.2 px one (0.56); one far away.
        px = torch.tensor([320.0, 240.0])
        def anchor(w, h, cx=160.0, cy=120.0):  # (cy, cx, h, w) normalised
            return [cy / 240, cx / 320, h / 240, w / 320]
        a = torch.tensor([anchor(18.2, 12), anchor(11.9, 8.1), anchor(7.8, 5.2), anchor(8, 8, 20, 20)])
        gt = torch.tensor([[0.5, 0.5, 12 / 320, 6 / 240, labels.DRONE]])
        shapes = loss.shape_iou(gt[:, None, 2:4] * px, a[:, [3, 2]] * px)
        # (centred, so where an anchor sits plays no part: the far 8 x 8 one fits at 48 / 88)
        np.testing.assert_allclose(shapes[0].numpy(), [72 / 218.4, 71.4 / 96.99, 40.56 / 72, 48 / 88], atol=1e-3)
        lab, _ = loss.match(gt, a, anc.corners(a))
        self.assertEqual(lab.tolist(), [1, 1, 1, 0])       # any overlap of 0.1 joins the best three
        lab, _ = loss.match(gt, a, anc.corners(a), shape_min=0.5)
        self.assertEqual(lab.tolist(), [-1, 1, 1, 0])      # the tall anchor is left out, not background
        # the best anchor stays positive whatever its shape: no box goes unmatched
        lone = torch.tensor([anchor(18.2, 12), anchor(8, 8, 20, 20), anchor(8, 8, 300, 220)])
        lab, _ = loss.match(gt, lone, anc.corners(lone), shape_min=0.9)
        self.assertEqual(lab.tolist(), [1, 0, 0])

    def test_the_iou_loss_adds_each_positives_giou_loss_and_nothing_at_weight_0(self):
        import torch
        import loss
        # Two 10 x 10 px anchors on a 100 x 100 input, the first positive, the second background.
        a = torch.tensor([[0.5, 0.5, 0.1, 0.1], [0.2, 0.2, 0.1, 0.1]])
        lab = torch.tensor([[1, 0]])
        tgt = torch.zeros(1, 2, 4)                        # the box is the anchor itself
        logits = torch.zeros(1, 2, 2)
        pred = torch.zeros(1, 2, 4)
        pred[0, 0, 1] = 5.0       # x offset 5 * 0.1 variance * 10 px: half a box to the right
        pred[0, 1] = 3.0          # the background anchor's box plays no part
        _, plain, cls_plain = loss.multibox(pred, logits, lab, tgt)
        self.assertAlmostEqual(float(plain), 4.5, places=5)  # smooth L1 of 5: 5 - 0.5
        total, box, cls = loss.multibox(pred, logits, lab, tgt, a, 2.0)
        # IoU 5 x 10 / (15 x 10) = 1/3, the enclosing box is the union: GIoU loss 2/3, weighed twice
        self.assertAlmostEqual(float(box - plain), 4.0 / 3.0, places=4)
        self.assertAlmostEqual(float(cls), float(cls_plain), places=6)
        self.assertAlmostEqual(float(total), float(box + cls), places=5)
        _, box0, _ = loss.multibox(pred, logits, lab, tgt, a, 0.0)
        self.assertEqual(float(box0), float(plain))
        # a box past the frame's edge is scored as the engine reports it, clamped to the frame:
        # anchor and drone at x 0.90-1.00, the prediction 0.04 to the right (0.94-1.04) is
        # 0.94-1.00 in the frame and overlaps by 0.6 (unclamped it would by 3/7)
        edge = torch.tensor([[0.5, 0.95, 0.1, 0.1], [0.2, 0.2, 0.1, 0.1]])
        off = torch.zeros(1, 2, 4)
        off[0, 0, 1] = 4.0
        off.requires_grad_(True)
        _, b, _ = loss.multibox(off, logits, lab, tgt, edge, 1.0)
        self.assertAlmostEqual(float(b) - 3.5, 0.4, places=4)  # smooth L1 of 4 is 3.5
        b.backward()
        self.assertGreater(float(off.grad[0, 0, 1]), 0.0)  # still pulled back by the edge it keeps in view


class Augment(unittest.TestCase):
    def test_a_mirror_moves_the_box_and_keeps_its_class(self):
        import data
        pixels = np.zeros((1, 240, 320, 3), np.uint8)
        pixels[0, :, :160] = 200  # left half bright
        boxes = [np.array([[0.2, 0.5, 0.1, 0.1, labels.BIRD]], np.float32)]
        for seed in range(20):
            x, out = data.augment(pixels, boxes, np.random.default_rng(seed))
            mirrored = x[0, 0, 120, 300] > x[0, 0, 120, 20]
            self.assertAlmostEqual(float(out[0][0, 0]), 0.8 if mirrored else 0.2, places=5)
            self.assertEqual(out[0][0, 4], labels.BIRD)
            self.assertEqual(out[0].shape, (1, 5))


class DeployCrop(unittest.TestCase):
    @staticmethod
    def frame(h=336, w=448):
        """h x w whose pixels spell their own row and column, so a crop says where it came from."""
        y, x = np.mgrid[0:h, 0:w]
        return np.stack([y % 256, x % 256, (y // 256) * 16 + x // 256], -1).astype(np.uint8)

    @staticmethod
    def origin(crop):
        c = crop[0, 0].astype(int)
        return c[0] + 256 * (c[2] // 16), c[1] + 256 * (c[2] % 16)

    def test_a_crop_keeps_the_drones_whose_centre_it_holds_in_its_own_terms_and_clips_them(self):
        import data
        big = self.frame()
        # centre (224, 168) px: inside every 320 x 240 crop; (2, 2) px: inside only one at the corner;
        # (440, 168): inside none (a crop's right edge reaches 448 only from column 128, where 440 is
        # 312 in, and the box runs 20 px past the crop's right edge then)
        objects = np.array([[0.5, 0.5, 40 / 448, 30 / 336, 0], [2 / 448, 2 / 336, 8 / 448, 8 / 336, 0],
                            [440 / 448, 0.5, 40 / 448, 30 / 336, 0]], np.float32)
        seen_cut, corner_kept = False, 0
        for seed in range(40):
            crop, out = data.deploy_crop(big, objects, np.random.default_rng(seed))
            self.assertEqual(crop.shape, (240, 320, 3))
            y0, x0 = self.origin(crop)
            self.assertTrue(np.array_equal(crop, big[y0:y0 + 240, x0:x0 + 320]))
            px = out[:, :4] * np.array([320, 240, 320, 240])
            # the middle drone: 40 x 30 px, at the same place in the camera's pixels
            np.testing.assert_allclose(px[0], [224 - x0, 168 - y0, 40, 30], atol=1e-3)
            self.assertEqual(out[0, 4], 0)
            for cx, cy, w, h in px[1:]:
                self.assertTrue(-1e-3 <= cx - w / 2 and cx + w / 2 <= 320 + 1e-3 and -1e-3 <= cy - h / 2 and cy + h / 2 <= 240 + 1e-3)
            third_kept = 440 - x0 < 320
            self.assertEqual(len(out), 1 + (x0 <= 2 and y0 <= 2) + third_kept)
            corner_kept += x0 <= 2 and y0 <= 2
            if third_kept:  # cut by the crop's right edge: what is left of it
                seen_cut = True
                right = out[-1, :4] * np.array([320, 240, 320, 240])
                np.testing.assert_allclose(right, [(420 - x0 + 320) / 2, 168 - y0, 320 - (420 - x0), 30], atol=1e-3)
        self.assertTrue(seen_cut)
        # Each crop is drawn around one of the three: the corner drone, which a crop anywhere
        # would hold once in 129 x 97 draws, is held about a third of the time.
        self.assertGreater(corner_kept, 5)

    def test_a_frame_without_objects_is_cropped_anywhere(self):
        import data
        big = self.frame()
        starts = {self.origin(data.deploy_crop(big, np.zeros((0, 5), np.float32), np.random.default_rng(s))[0])
                  for s in range(30)}
        self.assertGreater(len(starts), 25)
        for y0, x0 in starts:
            self.assertTrue(0 <= y0 <= 96 and 0 <= x0 <= 128)

    def test_the_fraction_picks_the_whole_training_frame_or_a_crop_of_the_larger_one(self):
        import train

        class Source:
            def __init__(self, pixels):
                self.pixels = pixels
                self.objects = [np.array([[0.5, 0.5, 0.1, 0.1, 0]], np.float32)]
        small = Source(np.zeros((1, 240, 320, 3), np.uint8))
        big = Source(self.frame()[None])
        deploy = {id(small): big}
        rng = np.random.default_rng(5)
        def is_whole(frame):  # the training-size frame is all zeros
            return frame.shape == (240, 320, 3) and not frame.any()
        self.assertTrue(all(is_whole(train.training_frame(small, 0, deploy, 0.0, rng)[0]) for _ in range(20)))
        crops = [train.training_frame(small, 0, deploy, 1.0, rng)[0] for _ in range(20)]
        self.assertTrue(all(c.shape == (240, 320, 3) and c.any() for c in crops))  # from the frame that spells itself
        half = sum(is_whole(train.training_frame(small, 0, deploy, 0.5, rng)[0]) for _ in range(400))
        self.assertTrue(150 < half < 250, half)
        self.assertTrue(is_whole(train.training_frame(small, 0, {}, 1.0, rng)[0]))  # no larger frame: whole

    def test_native_crops_come_from_the_stored_frame_at_its_own_size(self):
        import train
        from PIL import Image
        with tempfile.TemporaryDirectory() as d:
            stored = self.frame(480, 640)
            Image.fromarray(stored).save(os.path.join(d, "big.png"))  # lossless: the crop spells where it was
            Image.fromarray(self.frame(200, 300)).save(os.path.join(d, "small.png"))

            class Source:
                def __init__(self, pixels, name):
                    self.pixels = pixels
                    self.paths = [os.path.join(d, name)]
                    self.objects = [np.array([[0.5, 0.5, 0.1, 0.1, 0]], np.float32)]
            small = Source(np.zeros((1, 240, 320, 3), np.uint8), "big.png")
            # the crops at the blob's input come from a frame spelled inverted, so no crop of it
            # reads as one of the stored frame
            deploy = {id(small): Source((255 - self.frame())[None], "big.png")}
            rng = np.random.default_rng(11)
            for _ in range(10):
                crop, out = train.training_frame(small, 0, deploy, 0.0, rng, native=1.0)
                y0, x0 = self.origin(crop)
                self.assertEqual(crop.shape, (240, 320, 3))
                self.assertTrue(np.array_equal(crop, stored[y0:y0 + 240, x0:x0 + 320]))
                # the drone, 64 x 48 px at (320, 240) in the stored frame, keeps those pixels in the
                # crop (no resize), clipped where the crop's edge cuts it
                left, right = max(288 - x0, 0), min(352 - x0, 320)
                top, bottom = max(216 - y0, 0), min(264 - y0, 240)
                np.testing.assert_allclose(out[0, :4] * [320, 240, 320, 240],
                                           [(left + right) / 2, (top + bottom) / 2, right - left, bottom - top], atol=1e-3)
            # native 0.25 and crops at the blob's input 0.5: a quarter whole, a quarter native
            kinds = {"whole": 0, "native": 0, "deploy": 0}
            for _ in range(800):
                crop, _ = train.training_frame(small, 0, deploy, 0.5, rng, native=0.25)
                if not crop.any():
                    kinds["whole"] += 1
                else:
                    y0, x0 = self.origin(crop)
                    native = np.array_equal(crop, stored[y0:y0 + 240, x0:x0 + 320])
                    kinds["native" if native else "deploy"] += 1
            self.assertTrue(150 < kinds["whole"] < 250 and 150 < kinds["native"] < 250, kinds)
            self.assertTrue(320 < kinds["deploy"] < 480, kinds)
            # a stored frame smaller than the training input trains whole
            tiny = Source(np.zeros((1, 240, 320, 3), np.uint8), "small.png")
            self.assertFalse(train.training_frame(tiny, 0, {}, 0.0, rng, native=1.0)[0].any())


class FalseAlarms(unittest.TestCase):
    def test_boxes_off_every_drone_count_on_a_bird_or_on_nothing(self):
        import eval as ev
        drone = np.array([[0.1, 0.1, 0.2, 0.2]])
        bird = np.array([[0.6, 0.6, 0.7, 0.7]])
        boxes = np.array([[0.1, 0.1, 0.2, 0.2], [0.6, 0.6, 0.7, 0.7], [0.3, 0.8, 0.4, 0.9], [0.4, 0.4, 0.5, 0.5]])
        scores = np.array([0.9, 0.8, 0.7, 0.2])  # the last is under the threshold
        fa = ev.false_alarms([(boxes, scores), (np.zeros((0, 4)), np.zeros(0))], [drone, np.zeros((0, 4))],
                             [bird, bird], 0.5)
        self.assertEqual(fa["birds"], 2)
        self.assertAlmostEqual(fa["on_bird_per_100_frames"], 50.0)  # 1 in 2 frames
        self.assertAlmostEqual(fa["on_nothing_per_100_frames"], 50.0)
        self.assertAlmostEqual(fa["birds_taken_for_drones"], 0.5)


class FrameEdge(unittest.TestCase):
    def test_drones_cut_by_the_frame_are_scored_apart_and_a_box_on_one_is_not_false_for_the_rest(self):
        import eval as ev
        clear = [0.4, 0.4, 0.5, 0.5]
        sliver = [0.2, 0.995, 0.4, 1.0]  # a near drone below the frame: 2 input pixels of it in view
        side = [0.0, 0.3, 0.05, 0.4]     # cut by the left edge
        gts = [np.array([clear, sliver]), np.array([side])]
        # the clear drone found; a low-IoU box near the sliver (a miss); the side one found at a
        # score above the clear one's, so counted among the clear ones it would be true
        preds = [(np.array([clear, [0.2, 0.9, 0.4, 0.95]]), np.array([0.6, 0.7])),
                 (np.array([side]), np.array([0.9]))]
        res = ev.split_metrics(preds, gts)
        edge = res["by_frame_edge"]
        self.assertEqual(edge["clear of the edge"]["boxes"], 1)
        self.assertEqual(edge["cut by the edge"]["boxes"], 2)
        # clear: the 0.9 box on the side drone is ignored, the 0.7 one on nothing is false and
        # ranks first, so the clear drone is found at precision 1/2
        self.assertAlmostEqual(edge["clear of the edge"]["map50"], 0.5, places=3)
        # cut: the side drone first (precision 1 to recall 1/2), the sliver never
        self.assertAlmostEqual(edge["cut by the edge"]["map50"], 51 / 101, places=3)
        # by size (the side of the box's area, input pixels) within each: the clear drone is
        # 32 x 24 px (medium), the sliver 64 x 1.2 px (small), the side one 16 x 24 px (medium)
        self.assertEqual(list(edge["clear of the edge"]["by_size"]), ["medium 16-48"])
        self.assertEqual({k: v["boxes"] for k, v in edge["cut by the edge"]["by_size"].items()},
                         {"small 8-16": 1, "medium 16-48": 1})
        import metrics
        self.assertEqual([m.tolist() for m in metrics.edge_masks(gts, 320, 240)], [[False, True], [True]])


    def test_clear_drones_are_also_scored_in_fine_buckets_by_their_box_side(self):
        import eval as ev
        speck = [0.5, 0.5, 0.5 + 3 / 320, 0.5 + 2 / 240]  # 3 x 2 input px: side 2.4
        near = [0.1, 0.1, 0.1 + 40 / 320, 0.1 + 10 / 240]  # 40 x 10 px: side 20
        res = ev.split_metrics([(np.array([speck]), np.array([0.8]))], [np.array([speck, near])])
        fine = res["by_frame_edge"]["clear of the edge"]["by_fine_size"]
        self.assertEqual(set(fine), {"2-3", ">=8"})
        self.assertAlmostEqual(fine["2-3"]["map50"], 1.0)
        self.assertAlmostEqual(fine[">=8"]["map50"], 0.0)


class Contrast(unittest.TestCase):
    def test_a_dark_drone_on_dark_grass_has_little_contrast_and_on_bright_sky_much(self):
        import eval as ev
        grass = np.full((480, 640), 50.0, np.float32)
        grass[200:210, 300:320] = 40.0  # the quadcopter, a little darker than the grass
        self.assertAlmostEqual(ev.drone_contrast(grass, (300, 200, 319, 209)), 10.0)
        sky = np.full((480, 640), 200.0, np.float32)
        sky[200:210, 300:320] = 40.0
        self.assertAlmostEqual(ev.drone_contrast(sky, (300, 200, 319, 209)), 160.0)
        self.assertGreaterEqual(ev.drone_contrast(sky, (-5, -5, 3, 3)), 0.0)  # at the corner: clipped, no error

    def test_recall_is_binned_by_contrast_over_the_mid_ranges_only(self):
        import eval as ev
        hit = np.array([True, False, True, True, False])
        ranges = np.array([10.0, 12.0, 15.0, 30.0, 5.0])  # the last two are out of 8-20 m
        contrast = np.array([10.0, 20.0, 100.0, 5.0, 100.0])
        bins = ev.recall_by_contrast(hit, ranges, contrast)
        self.assertEqual([b[2] for b in bins], [1, 1, 0, 1])
        self.assertEqual([b[3] for b in bins], [1.0, 0.0, None, 1.0])


class SweepBins(unittest.TestCase):
    def test_recall_to_20m_and_at_20_to_40m_count_their_own_frames_only(self):
        import eval as ev
        ranges = np.array([3.0, 11.0, 19.0, 21.0, 25.0, 33.0, 39.0])
        hit = np.array([True, True, False, True, False, False, False])
        sweep = {}
        ev.sweep_bins(hit, ranges, sweep, "k")
        self.assertAlmostEqual(sweep["k_recall_to_20m"], 2 / 3)
        self.assertAlmostEqual(sweep["k_recall_20_to_40m"], 1 / 4)
        self.assertEqual(sweep["k_reach_0.9_m"], 12.0)  # 18-20 m fails; the bins between are empty
        none = {}
        ev.sweep_bins(np.array([True]), np.array([5.0]), none, "k")
        self.assertIsNone(none["k_recall_20_to_40m"])

    def test_each_bin_carries_the_95_percent_interval_of_its_recall(self):
        import eval as ev
        lo, hi = ev.wilson_interval(50, 100)  # the textbook case: 0.404-0.596
        self.assertAlmostEqual(lo, 0.4038, places=4)
        self.assertAlmostEqual(hi, 0.5962, places=4)
        self.assertEqual(ev.wilson_interval(0, 0), (None, None))
        self.assertEqual(ev.wilson_interval(0, 5)[0], 0.0)
        self.assertEqual(ev.wilson_interval(5, 5)[1], 1.0)
        # Bins of 82 and 410 frames at the same recall: the larger is the narrower, both hold it.
        sweep = {}
        ranges = np.concatenate([np.full(82, 11.0), np.full(410, 15.0)])
        hit = np.concatenate([np.arange(82) < 72, np.arange(410) < 360])
        ev.sweep_bins(hit, ranges, sweep, "k")
        small, large = sweep["k"]
        self.assertEqual(small[:3], [10.0, 12.0, 82])
        self.assertAlmostEqual(small[3], 72 / 82)
        for b in (small, large):
            self.assertLess(b[4], b[3])
            self.assertGreater(b[5], b[3])
        self.assertLess(large[5] - large[4], small[5] - small[4])
        self.assertLess(small[4], 0.9)  # 0.878 of 82 frames does not rule out 0.9
        self.assertGreater(small[5], 0.9)


class FlightSummary(unittest.TestCase):
    @staticmethod
    def run_metrics(has_net, sep=None, entries=1, captured=False, ttc=None, false_frames=0, offboard_s=5.0):
        return {"has_net": has_net, "min_separation_m": sep, "offboard_entries": entries,
                "captured": captured, "time_to_capture_s": ttc, "time_in_offboard_s": offboard_s,
                "vision": {"frames_false_alarm": false_frames}}

    def test_runs_with_nothing_to_avoid_count_each_takeover_and_its_time(self):
        import flight
        m = self.run_metrics
        s = flight.summarise([(1, m(False, entries=0, offboard_s=0.0)), (2, m(False, entries=2, offboard_s=12.5)),
                              (3, None), (4, m(False, entries=1, offboard_s=3.0))])
        self.assertEqual(s["runs_taken_over"], 2)
        self.assertEqual(s["offboard_entries"], 3)
        self.assertAlmostEqual(s["time_in_offboard_s"], 15.5)
        self.assertIn("| 1 (2) | 2 (3); 15.5 |", flight.table({("embedded", "birds_only"): s})[2])

    def test_a_parameter_file_reaches_the_simulator_and_names_its_rows_and_defaults_pass_none(self):
        import flight
        cmd = flight.command("sim", "s.yaml", "embedded", "build/tuned.params", 7, "out")
        self.assertEqual(cmd[cmd.index("--params") + 1], "build/tuned.params")
        self.assertEqual(cmd[cmd.index("--seed") + 1], "7")
        self.assertNotIn("--model", cmd)
        plain = flight.command("sim", "s.yaml", "m.kmodel", flight.DEFAULTS, 7, "out")
        self.assertNotIn("--params", plain)
        self.assertEqual(plain[plain.index("--model") + 1], "m.kmodel")
        self.assertEqual(flight.variant_name("embedded", "build/tuned.params"), "embedded + tuned.params")
        self.assertEqual(flight.variant_name("embedded", flight.DEFAULTS), "embedded")

    def test_avoidance_runs_give_the_worst_and_median_separation_and_the_seeds_under_3m(self):
        import flight
        m = self.run_metrics
        s = flight.summarise([(1, m(False, 5.0, false_frames=4)), (2, m(False, 2.5, entries=2)),
                              (3, None), (4, m(False, 8.0, false_frames=10)),
                              (5, m(False, 2.9, false_frames=6))])
        self.assertFalse(s["has_net"])
        self.assertEqual(s["runs"], 5)
        self.assertEqual(s["failed_runs"], [3])
        self.assertAlmostEqual(s["min_separation_m"], 2.5)
        self.assertAlmostEqual(s["median_separation_m"], (2.9 + 5.0) / 2)
        self.assertEqual(s["seeds_under_3m"], [2, 5])
        self.assertEqual(s["repeat_entries"], [2])
        self.assertAlmostEqual(s["false_alarm_frames_median"], 5.0)
        row = flight.table({("embedded", "headon"): s})[2]
        self.assertIn("2.50 / 3.95", row)
        self.assertIn("| 2 (2, 5) |", row)

    def test_net_runs_count_captures_and_a_missed_capture_has_no_time(self):
        import flight
        m = self.run_metrics
        s = flight.summarise([(1, m(True, captured=True, ttc=6.0)), (2, m(True)),
                              (3, m(True, captured=True, ttc=5.0, entries=3))])
        self.assertTrue(s["has_net"])
        self.assertEqual(s["captures"], 2)
        self.assertAlmostEqual(s["capture_time_median_s"], 5.5)
        self.assertEqual(s["repeat_entries"], [3])
        self.assertIsNone(s["min_separation_m"])  # a net the whole run: no separation to judge
        row = flight.table({("a.kmodel", "track"): s})[2]
        self.assertIn("| a.kmodel | track | – | – | 2 / 3 | 5.5 |", row)

    def test_a_run_that_releases_its_net_shows_its_captures_and_its_separation(self):
        import flight
        m = self.run_metrics
        s = flight.summarise([(1, m(True, sep=5.4)), (2, m(True, sep=2.0)), (3, m(True, sep=8.0))])
        self.assertEqual(s["captures"], 0)
        self.assertAlmostEqual(s["min_separation_m"], 2.0)
        self.assertEqual(s["seeds_under_3m"], [2])
        self.assertIn("| 2.00 / 5.40 | 1 (2) | 0 / 3 |", flight.table({("embedded", "net_release"): s})[2])

    def test_mining_keeps_every_recipe_line_of_both_lists_and_no_comment_and_a_run_without_a_list_gives_none(self):
        import flight
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "false_alarms.txt"), "w") as f:
                f.write("# frames with a box on nothing\nsim/scenarios/a.yaml 1 870000 0 0\n\n"
                        "sim/scenarios/a.yaml 1 1370000 0 0\n")
            self.assertEqual(flight.mined_lines(d), ["sim/scenarios/a.yaml 1 870000 0 0",
                                                     "sim/scenarios/a.yaml 1 1370000 0 0"])
            with open(os.path.join(d, "missed.txt"), "w") as f:
                f.write("# frames with a drone and no box on it\nsim/scenarios/a.yaml 1 2070000 0 0\n")
            self.assertEqual(flight.mined_lines(d)[2:], ["sim/scenarios/a.yaml 1 2070000 0 0"])
            self.assertEqual(flight.mined_lines(os.path.join(d, "no-such-run")), [])

    def test_one_scenario_flag_takes_several_files_and_each_is_checked(self):
        import flight
        with tempfile.TemporaryDirectory() as d:
            first = os.path.join(d, "a.yaml")
            open(first, "w").close()
            missing = os.path.join(d, "b.yaml")
            with self.assertRaises(SystemExit) as e:
                flight.main(["--sim", sys.executable, "--scenario", first, missing])
            self.assertEqual(str(e.exception), "flight: no such file: %s" % missing)


class FlightParams(unittest.TestCase):
    # A stand-in for kestrel-sim: it refuses every line of a .params file that names BAD_NAME,
    # as the firmware refuses an unknown name, and writes metrics.json with the counts.
    FAKE_SIM = (
        "#!/usr/bin/python3\n"
        "import json, os, sys\n"
        "a = sys.argv\n"
        "out, prm = a[a.index('--out') + 1], a[a.index('--params') + 1]\n"
        "rows = [r for r in open(prm) if r.strip()]\n"
        "bad = [i + 1 for i, r in enumerate(rows) if 'BAD_NAME' in r]\n"
        "for i in bad: print('kestrel-sim: params: %s:%d: unknown parameter' % (prm, i), file=sys.stderr)\n"
        "os.makedirs(out, exist_ok=True)\n"
        "json.dump({'params_applied': len(rows) - len(bad), 'params_refused': len(bad)},\n"
        "          open(os.path.join(out, 'metrics.json'), 'w'))\n")

    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.sim = os.path.join(self.dir.name, "sim")
        with open(self.sim, "w") as f:
            f.write(self.FAKE_SIM)
        os.chmod(self.sim, 0o755)
        self.scenario = os.path.join(self.dir.name, "s.yaml")
        open(self.scenario, "w").close()

    def tearDown(self):
        self.dir.cleanup()

    def params(self, name, rows):
        path = os.path.join(self.dir.name, name)
        with open(path, "w") as f:
            f.write(rows)
        return path

    def test_a_file_the_firmware_takes_whole_passes_and_one_with_a_refused_line_is_named(self):
        import flight
        good = self.params("good.params", "1\t191\tCONF_MIN\t0.6\t9\n")
        bad = self.params("bad.params", "1\t191\tCONF_MIN\t0.6\t9\n1\t191\tBAD_NAME\t1\t9\n")
        out = os.path.join(self.dir.name, "check")
        self.assertIsNone(flight.check_params(self.sim, self.scenario, good, out))
        why = flight.check_params(self.sim, self.scenario, bad, out)
        self.assertIn("refused 1 of its lines", why)
        self.assertIn("bad.params:2: unknown parameter", why)
        # A simulator that writes no metrics (it would not fly) is no pass either
        self.assertIn("did not fly", flight.check_params(sys.executable, self.scenario, good, out))

    def test_the_study_stops_before_it_flies_when_a_file_is_not_taken_whole(self):
        import flight
        bad = self.params("bad.params", "1\t191\tBAD_NAME\t1\t9\n")
        work = os.path.join(self.dir.name, "work")
        with self.assertRaises(SystemExit) as e:
            flight.main(["--sim", self.sim, "--scenario", self.scenario, "--params", flight.DEFAULTS,
                         "--params", bad, "--work", work, "--seeds", "2"])
        self.assertTrue(str(e.exception).startswith("flight: %s: the firmware refused 1" % bad))
        self.assertEqual(sorted(os.listdir(work)), ["params-check-0"])  # nothing flown


class MinedFrames(unittest.TestCase):
    def test_the_synthetic_share_runs_over_the_dump_then_the_mined_frames(self):
        import train
        dump, mined = list(range(5)), list(range(3))
        self.assertEqual(train.pick_source(dump, mined, 4), (dump, 4))
        self.assertEqual(train.pick_source(dump, mined, 5), (mined, 0))
        self.assertEqual(train.pick_source(dump, mined, 7), (mined, 2))


class Batches(unittest.TestCase):
    def test_the_real_share_of_each_batch_follows_the_fraction_asked_for(self):
        import train
        for fraction, n_real in ((0.25, 4), (0.5, 8), (0.0, 0)):
            gen = train.batches(np.random.default_rng(1), 100, 40, 16, fraction)
            for _ in range(12):  # past a whole pass over the real frames
                pick = next(gen)
                self.assertEqual(len(pick), 16)
                self.assertEqual(sum(s == "real" for s, _ in pick), n_real)
        no_real = next(train.batches(np.random.default_rng(1), 100, 0, 16, 0.5))
        self.assertTrue(all(s == "syn" for s, _ in no_real))


class FineTune(unittest.TestCase):
    def test_init_gives_back_the_weights_anchors_and_head_it_was_saved_with_and_its_hash(self):
        import hashlib
        import torch
        import net
        import train
        torch.manual_seed(3)
        model = net.Detector(fine_head=False, fine_blocks=3)
        shapes = [[[3.0, 2.0]]] * len(model.box_heads)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "final.pt")
            torch.save(dict(model=model.state_dict(), shapes=shapes, fine_head=False, fine_blocks=3,
                            summary={"steps": 7}), path)
            init = train.load_init(path)
            with open(path, "rb") as f:
                self.assertEqual(init["sha256"], hashlib.sha256(f.read()).hexdigest())
            # a model saved before the stride-4 depth was recorded has the depth it had then
            torch.save(dict(model={}, shapes=shapes, fine_head=True), path)
            self.assertEqual(train.load_init(path)["fine_blocks"], 2)
        self.assertEqual((init["shapes"], init["fine_head"], init["fine_blocks"], init["summary"]),
                         (shapes, False, 3, {"steps": 7}))
        again = net.Detector(fine_head=init["fine_head"], fine_blocks=init["fine_blocks"])
        again.load_state_dict(init["model"])
        for k, v in model.state_dict().items():
            self.assertTrue(torch.equal(v, again.state_dict()[k]), k)


class Resume(unittest.TestCase):
    def test_a_resumed_run_records_where_it_resumed_its_whole_training_time_and_the_host(self):
        """A resumed run draws other batches than an uninterrupted one, and the same seed and data
        gave another model on another machine: the summary (and so the manifest) must say both."""
        import json
        import time
        from unittest import mock
        from PIL import Image
        import train
        with tempfile.TemporaryDirectory() as d:
            syn = os.path.join(d, "synth")
            os.makedirs(os.path.join(syn, "images"))
            os.makedirs(os.path.join(syn, "labels"))
            lists = {"train": [], "val": [], "test": []}
            for i in range(6):
                name = f"{i:06d}"
                Image.new("RGB", (640, 480), (90 + 20 * i, 120, 200)).save(os.path.join(syn, "images", name + ".jpg"))
                with open(os.path.join(syn, "labels", name + ".txt"), "w") as f:
                    f.write(f"0 0.5 0.5 {0.02 * (i + 1):.2f} {0.015 * (i + 1):.3f}\n")
                lists["train" if i < 4 else "val" if i == 4 else "test"].append(f"images/{name}.jpg")
            for split, names in lists.items():
                with open(os.path.join(syn, f"{split}.txt"), "w") as f:
                    f.write("\n".join(names) + "\n")
            out = os.path.join(d, "out")
            args = ["--synthetic", syn, "--out", out, "--batch", "2", "--threads", "1", "--no-export",
                    "--checkpoint-every", "1", "--resume"]

            def summary():
                with open(os.path.join(out, "train_summary.json")) as f:
                    return json.load(f)

            clock = [1000.0]
            def tick():  # every call to the clock is 5 s later: the training time is known
                clock[0] += 5.0
                return clock[0]
            with mock.patch.object(train.time, "time", side_effect=tick):
                self.assertEqual(train.main(args + ["--steps", "2"]), 0)
                first = summary()
                self.assertEqual(train.main(args + ["--steps", "3"]), 0)
                second = summary()
        self.assertEqual(first["resumed_at_steps"], [])
        self.assertEqual(second["resumed_at_steps"], [2])
        self.assertGreater(first["train_seconds"], 0.0)
        # the second run adds its own step to the first run's time, up to its last checkpoint
        self.assertGreater(second["train_seconds"], first["train_seconds"])
        import torch
        self.assertEqual(second["host"]["torch"], torch.__version__)
        self.assertEqual(second["host"]["threads"], 1)
        self.assertTrue(second["host"]["cpu"])


class Network(unittest.TestCase):
    def test_fine_blocks_deepen_the_stride_4_stage_and_nothing_else(self):
        import torch
        import net

        def blocks_at(model, rows):
            shapes = []
            x = model.stem((torch.zeros(1, 3, net.INPUT_H, net.INPUT_W), None))
            for b in model.blocks:
                x = b(x)
                shapes.append(x[0].shape[-2])
            return shapes.count(rows)

        base, deep = net.Detector(fine_head=True), net.Detector(fine_head=True, fine_blocks=4)
        self.assertEqual((blocks_at(base, 60), blocks_at(deep, 60)), (2, 4))
        for rows in (120, 30, 15, 8):
            self.assertEqual(blocks_at(base, rows), blocks_at(deep, rows), rows)
        with torch.no_grad():
            nb, _ = base.eval()(torch.zeros(1, 3, net.INPUT_H, net.INPUT_W))
            nd, _ = deep.eval()(torch.zeros(1, 3, net.INPUT_H, net.INPUT_W))
        self.assertEqual(nb.shape, nd.shape)  # the same maps, so the same anchors

    def test_the_heads_tap_the_same_strides_at_the_training_and_the_deployed_input(self):
        """The blob runs the trained weights on a larger input: every head must sit on the same
        stage there, so its maps grow with the input and its anchors with them."""
        import anchors as anc
        import net
        model = net.Detector(fine_head=True)
        shapes = [[(4.0, 3.0)] * net.ANCHORS_PER_CELL] * 6
        for (h, w), maps in (((net.INPUT_H, net.INPUT_W), [(60, 80), (30, 40), (15, 20), (8, 10), (4, 5), (2, 3)]),
                             ((336, 448), [(84, 112), (42, 56), (21, 28), (11, 14), (6, 7), (3, 4)])):
            geo = anc.map_geometry(model, h, w)
            self.assertEqual([g[:2] for g in geo], maps, (h, w))
            self.assertEqual([g[2][0] for g in geo], [4, 8, 16, 32, 64, 128])  # the stride of each map
            table = anc.build(model, shapes, h, w)
            self.assertEqual(len(table), 3 * sum(r * c for r, c in maps))
            # an anchor keeps its size in pixels, so a smaller share of the larger input
            np.testing.assert_allclose(table[0, 2:], [3.0 / h, 4.0 / w], rtol=1e-6)
        self.assertEqual((net.DEPLOY_H, net.DEPLOY_W), (336, 448))

    def test_the_top_down_path_feeds_the_stride_4_head_and_moves_no_anchor(self):
        """top_down adds the stride-8 tap, projected and doubled, into the stride-4 tap: the
        stride-4 head then depends on the deeper stage, and every map and anchor stays put."""
        import torch
        import anchors as anc
        import net
        torch.manual_seed(1)
        plain, td = net.Detector(fine_head=True), net.Detector(fine_head=True, top_down=True)
        self.assertEqual(td.layout()["top_down"], True)
        self.assertEqual(net.layout_of(dict(fine_head=True))["top_down"], False)  # saved before it
        self.assertFalse(net.Detector(fine_head=False, top_down=True).top_down)  # no stride-4 head
        shapes = [[(4.0, 3.0)] * net.ANCHORS_PER_CELL] * 6
        for h, w in ((net.INPUT_H, net.INPUT_W), (336, 448), (100, 132)):  # the last: odd maps
            self.assertEqual(anc.map_geometry(plain, h, w), anc.map_geometry(td, h, w), (h, w))
            np.testing.assert_array_equal(anc.build(plain, shapes, h, w), anc.build(td, shapes, h, w))
            with torch.no_grad():
                taps = td.eval().feature_maps((torch.zeros(1, 3, h, w), None))
            self.assertEqual(taps[0][0].shape[-2:], plain.eval().feature_maps((torch.zeros(1, 3, h, w), None))[0][0].shape[-2:])
        # With the path the stride-4 map differs from the bare tap; with its projection zeroed
        # it is the bare tap again.
        x = torch.randn(1, 3, net.INPUT_H, net.INPUT_W)
        with torch.no_grad():
            td.eval()
            with_path = td.feature_maps((x, None))[0][0]
            td.top_down = False
            bare = td.feature_maps((x, None))[0][0]
            td.top_down = True
            td.lateral.conv.weight.zero_()
            td.lateral.bn.bias.zero_()
            td.lateral.bn.running_mean.zero_()
            zeroed = td.feature_maps((x, None))[0][0]
        self.assertFalse(torch.allclose(with_path, bare))
        self.assertTrue(torch.equal(zeroed, bare))

    def test_the_export_writes_the_doubling_as_an_upsample_layer_in_its_input_quantisation(self):
        import torch
        import export
        import kmodel
        import net
        torch.manual_seed(2)
        model = net.Detector(fine_head=True, top_down=True).eval()
        pixels = np.random.default_rng(0).integers(0, 256, (2, 84, 112, 3), dtype=np.uint8)
        g, inp, box, score = export.build_graph(model, export.Calibration(model, pixels))
        ups = [l for l in g.layers if l["op"] == kmodel.OP_UPSAMPLE]
        self.assertEqual(len(ups), 1)
        (x,), y = ups[0]["inputs"], ups[0]["output"]
        (h, w, c, sx, zx, _), (oh, ow, oc, sy, zy, _) = g.tensors[x], g.tensors[y]
        # 84 x 112 pixels: 21 x 28 at stride 4, 11 x 14 at stride 8, so one row is cut
        self.assertEqual(((h, w), (oh, ow, oc)), ((11, 14), (21, 28, c)))
        self.assertEqual((sy, zy), (sx, zx))
        adds = [l for l in g.layers if l["op"] == kmodel.OP_ADD and y in l["inputs"]]
        self.assertEqual(len(adds), 1)
        self.assertEqual(g.tensors[adds[0]["output"]][:3], (oh, ow, oc))
        # The ONNX twin cuts the odd map's extra row as the engine's shorter output does, and
        # an even map needs no cut.
        import onnx_export
        self.assertIn(b"Slice", onnx_export.export(g, inp, box, score))
        even = np.random.default_rng(0).integers(0, 256, (2, 96, 128, 3), dtype=np.uint8)
        g2, inp2, box2, score2 = export.build_graph(model, export.Calibration(model, even))
        onnx_even = onnx_export.export(g2, inp2, box2, score2)
        self.assertIn(b"Resize", onnx_even)
        self.assertNotIn(b"Slice", onnx_even)

    def test_the_calibration_tail_leaves_out_each_inner_tensors_extremes_and_keeps_the_heads_whole(self):
        import torch
        import data
        import export
        import net
        torch.manual_seed(3)
        model = net.Detector(fine_head=True, top_down=True).eval()
        # 20 frames: two calibration batches, so the order statistics must carry across them
        pixels = np.random.default_rng(1).integers(0, 256, (20, 84, 112, 3), dtype=np.uint8)
        tail = 1e-3
        whole, cut = export.Calibration(model, pixels), export.Calibration(model, pixels, tail)
        with torch.no_grad(), net.Recorder() as rec:
            model(torch.from_numpy(data.to_input(pixels)))
        heads = {t for pair in rec.heads for t in pair}
        clipped = 0
        for t, v in enumerate(rec.values):
            ordered = np.sort(v.flatten().numpy())
            k = 1 if t in heads else max(1, int(tail * ordered.size))
            with self.subTest(tensor=t, k=k):
                self.assertAlmostEqual(whole.lo[t], ordered[0], places=4)
                self.assertAlmostEqual(whole.hi[t], ordered[-1], places=4)
                self.assertAlmostEqual(cut.lo[t], ordered[k - 1], places=4)
                self.assertAlmostEqual(cut.hi[t], ordered[-k], places=4)
            clipped += cut.hi[t] < whole.hi[t] - 1e-6
        self.assertGreater(clipped, len(rec.values) // 2)
        for bad in (-1e-6, 0.01, 0.5):
            with self.assertRaises(ValueError):
                export.Calibration(model, pixels, bad)

    def test_the_deployed_input_is_resized_as_the_engine_resizes_it(self):
        """vision/Preprocess.cpp: half-pixel centres, 8-bit weights, the last column and row
        clamped. At 2:1 that is the mean of each 2x2 block, which the training cache also gives."""
        from PIL import Image
        import data
        with tempfile.TemporaryDirectory() as d:
            ramp = np.zeros((480, 640, 3), np.uint8)
            ramp[:, :, 0] = (np.arange(640) * 255 // 639)[None, :]
            ramp[:, :, 1] = (np.arange(480) * 255 // 479)[:, None]
            ramp[::2, ::2, 2] = 200  # a checkerboard of 2x2 blocks, one bright pixel in each
            path = os.path.join(d, "ramp.png")
            Image.fromarray(ramp).save(path)
            half = data.decode_as_engine(path, 240, 320).astype(int)
            blocks = ramp.astype(int).reshape(240, 2, 320, 2, 3).mean((1, 3))
            self.assertLessEqual(np.abs(half - blocks).max(), 1)
            deployed = data.decode_as_engine(path, 336, 448)
            self.assertEqual(deployed.shape, (336, 448, 3))
            # output column 1 samples source x = 1.5 * 640 / 448 - 0.5 = 1.643: taps 1 and 2,
            # weight round-down(0.643 * 256) = 164 on the second
            x0, x1, f = data._engine_taps(640, 448)
            self.assertEqual((int(x0[1]), int(x1[1]), int(f[1])), (1, 2, 164))
            self.assertEqual((int(x0[-1]), int(x1[-1]), int(f[-1])), (638, 639, 201))  # x = 638.79
            up0, up1, upf = data._engine_taps(4, 8)  # an upscale runs past the last column: clamped
            self.assertEqual((int(up0[-1]), int(up1[-1]), int(upf[-1])), (3, 3, 0))
            self.assertEqual((int(up0[0]), int(upf[0])), (0, 0))  # and before the first
            r = ramp[0, :, 0].astype(int)
            want = ((r[1] * (256 - 164) + r[2] * 164) * 256 + 32768) >> 16
            self.assertEqual(int(deployed[0, 1, 0]), want)

    def test_eval_reads_the_input_a_blob_runs_at_from_its_header(self):
        import struct
        import eval as ev
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "m.kmodel")
            head = bytearray(96)
            head[:4] = b"KSTM"
            struct.pack_into("<HHH", head, 72, 336, 448, 3)
            with open(path, "wb") as f:
                f.write(bytes(head))
            self.assertEqual(ev.model_input(path), (448, 336))
            with open(path, "wb") as f:
                f.write(b"not a blob")
            with self.assertRaises(SystemExit):
                ev.model_input(path)

    def test_every_convolution_pads_the_tensorflow_same_way(self):
        """The float net must see the pixels the int8 engine sees; the stride-1 layers pad inside
        the convolution (for speed), which must equal the explicit SAME pad of the others."""
        import torch
        import torch.nn.functional as F
        import net
        torch.manual_seed(0)
        model = net.Detector(fine_head=True).eval()
        convs = [m for m in model.modules() if isinstance(m, net.Conv)]
        self.assertTrue(any(c.pad_inside for c in convs) and not all(c.pad_inside for c in convs))
        for c in convs:
            for h, w in ((30, 40), (15, 20), (8, 10)):
                x = torch.randn(1, c.conv.in_channels, h, w)
                ref = F.conv2d(net.same_pad(x, c.k, c.stride), c.conv.weight, c.conv.bias, c.stride,
                               0, 1, c.conv.groups)
                if c.bn is not None:
                    ref = c.bn(ref)
                if c.relu6:
                    ref = torch.clamp(ref, 0.0, 6.0)
                got, _ = c((x, None))
                self.assertEqual(got.shape, ref.shape)
                self.assertTrue(torch.allclose(got, ref, atol=1e-5), f"k {c.k} stride {c.stride} at {h}x{w}")


if __name__ == "__main__":
    result = unittest.TextTestRunner(verbosity=1).run(unittest.defaultTestLoader.loadTestsFromModule(sys.modules[__name__]))
    failures = len(result.failures) + len(result.errors)
    if failures:
        print(f"Errors ({failures} failures, {result.testsRun} tests, {result.testsRun} ran, 0 checks, 0 ignored, 0 filtered out)")
    else:
        print(f"OK ({result.testsRun} tests, {result.testsRun} ran, 0 checks, 0 ignored, 0 filtered out)")
    sys.exit(1 if failures else 0)
