#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""make eval: the detector scored the way it flies. The int8 figures come from the C++ engine
(kestrel-detect --engine int8), the float ones from OpenCV DNN FP32 on the ONNX twin
(kestrel-detect --engine opencv), never from PyTorch.

  eval.py --model M.kmodel --detect build/host/kestrel-detect --out DIR
          [--synthetic DUMP] [--real drone-real-a] [--sweep SWEEP] [--encounter-sweep SWEEP]
          [--limit N] [--threshold 0.5]

Writes DIR/metrics.json, DIR/pr.png (precision-recall), DIR/recall_vs_range.png (the whole-frame
view, and the full-resolution window the firmware puts on a tracked target) and, for the
encounter sweep (kestrel-range-sweep --look encounter: the drone level with a cruising camera,
where a collision course first shows it), DIR/recall_vs_range_encounter.png; copies the metrics
into the model's manifest (M's name with .manifest.json) when --update-manifest."""
import argparse
import csv
import json
import os
import subprocess
import sys

import numpy as np
from PIL import Image

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "train"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "model"))
import kmodel  # noqa: E402
import labels  # noqa: E402
import metrics  # noqa: E402

# Size buckets and the frame-edge test are on half the camera's 640x480, whatever the model's
# input, so that each bucket holds the same drones for every model scored.
REF_W, REF_H = 320, 240


def model_input(path):
    """(width, height) of a blob's input: the header's copy of it (vision/ModelFormat.hpp)."""
    with open(path, "rb") as f:
        shape = kmodel.input_shape(f.read(kmodel.HEADER_BYTES))
    if shape is None:
        raise SystemExit(f"eval: {path} is not a kestrel model blob")
    return shape[1], shape[0]


def run_detect(detect, model, engine, images, out_json, threshold):
    cmd = [detect, "--model", model, "--engine", engine, "--threshold", str(threshold),
           "--json", out_json] + images
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    preds = {}
    sizes = {}
    for line in open(out_json):
        r = json.loads(line)
        f = r["file"]
        if f not in sizes:
            sizes[f] = Image.open(f).size
        w, h = sizes[f]
        drones = [x for x in r["boxes"] if x["class"] == "drone"]  # a bird box is no detection
        b = np.array([[x["x0"] / w, x["y0"] / h, x["x1"] / w, x["y1"] / h] for x in drones]).reshape(-1, 4)
        s = np.array([x["score"] for x in drones])
        preds[f] = (b, s)
    return [preds.get(f, (np.zeros((0, 4)), np.zeros(0))) for f in images]


def masked_ap(preds, gts, masks):
    """The counted boxes and AP@0.5 of the ground truth in masks; None when it holds none."""
    n = int(sum(m.sum() for m in masks))
    return {"boxes": n, "map50": metrics.average_precision(preds, gts, 0.5, masks)} if n else None


def by_size(preds, gts, within=None, buckets=metrics.SIZE_BUCKETS_PX):
    """AP@0.5 per size bucket, of the ground truth in `within` only when given."""
    out = {}
    for name, masks in metrics.size_masks(gts, REF_W, REF_H, buckets).items():
        if within is not None:
            masks = [m & w for m, w in zip(masks, within)]
        scored = masked_ap(preds, gts, masks)
        if scored:
            out[name] = scored
    return out


def split_metrics(preds, gts):
    res = {"images": len(gts), "boxes": int(sum(len(g) for g in gts)),
           "map50": metrics.average_precision(preds, gts, 0.5), "map50_95": metrics.map_coco(preds, gts),
           "by_size": by_size(preds, gts)}
    # The same AP with the drones the frame edge cuts left out (a box on one is neither true
    # nor false), and of those alone: how much of the split's score is the clipped ones.
    cut = metrics.edge_masks(gts, REF_W, REF_H)
    clear = [~m for m in cut]
    res["by_frame_edge"] = {}
    for name, masks in (("clear of the edge", clear), ("cut by the edge", cut)):
        scored = masked_ap(preds, gts, masks)
        if scored:
            res["by_frame_edge"][name] = dict(scored, by_size=by_size(preds, gts, masks))
    # Where the clear drones fade out: finer buckets, every box that matches no drone still
    # false in each (so a bucket's AP is the stricter, not COCO's, which drops those outside it).
    if any(m.any() for m in clear):
        res["by_frame_edge"]["clear of the edge"]["by_fine_size"] = by_size(preds, gts, clear, metrics.FINE_BUCKETS_PX)
    return res


def false_alarms(preds, gts, birds, threshold, iou_thr=0.3):
    """Drone boxes at or above threshold that overlap no drone (IoU < iou_thr): how many lie on
    a labelled bird and how many on nothing, per 100 frames; and the share of birds that carry
    such a box. These are what starts a track on no drone."""
    on_bird = on_nothing = birds_hit = birds_n = 0
    for (b, s), g, bd in zip(preds, gts, birds):
        birds_n += len(bd)
        false = b[s >= threshold]
        if len(g) and len(false):
            false = false[metrics.iou_matrix(g, false).max(0) < iou_thr]
        if len(false) == 0:
            continue
        near = metrics.iou_matrix(bd, false) >= iou_thr  # birds x false boxes
        n_on_bird = int(near.any(0).sum())
        on_bird += n_on_bird
        on_nothing += len(false) - n_on_bird
        birds_hit += int(near.any(1).sum())
    n = max(1, len(preds))
    return {"frames": len(preds), "birds": birds_n, "threshold": threshold,
            "on_bird_per_100_frames": 100.0 * on_bird / n, "on_nothing_per_100_frames": 100.0 * on_nothing / n,
            "birds_taken_for_drones": birds_hit / birds_n if birds_n else None}


def recall_at(preds, gts, threshold, iou_thr):
    hit = []
    for (b, s), g in zip(preds, gts):
        keep = b[s >= threshold]
        iou = metrics.iou_matrix(g, keep)
        hit.append(bool(len(keep)) and float(iou.max()) >= iou_thr)
    return np.array(hit)


def wilson_interval(hits, n, z=1.96):
    """The 95 % (Wilson) interval of a recall of hits in n frames: at 82 frames a bin's 0.88 is
    0.79-0.93, which cannot tell a 0.9 target met from missed (docs/detector.md)."""
    if n == 0:
        return None, None
    p = hits / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return round(float(max(0.0, centre - half)), 4), round(float(min(1.0, centre + half)), 4)


def sweep_bins(hit, ranges, sweep, key):
    """Recall per 2 m bin (with its 95 % interval), to 20 m, and the farthest range every bin out
    to still reaches 0.9."""
    edges = np.arange(0, 42, 2.0)
    per = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        m = (ranges >= lo) & (ranges < hi)
        if m.any():
            n = int(m.sum())
            per.append([float(lo), float(hi), n, float(hit[m].mean()), *wilson_interval(int(hit[m].sum()), n)])
    sweep[key] = per
    far = hit[ranges <= 20.0]
    sweep[f"{key}_recall_to_20m"] = float(far.mean()) if len(far) else None
    # where a collision course is first seen: what the encounter sweep is for
    first = hit[(ranges >= 20.0) & (ranges <= 40.0)]
    sweep[f"{key}_recall_20_to_40m"] = float(first.mean()) if len(first) else None
    reach = 0.0
    for lo, hi, n, r, _, _ in per:
        if r < 0.9:
            break
        reach = hi
    sweep[f"{key}_reach_0.9_m"] = reach


# Luma levels between a drone and what lies around it: where misses at mid range come from
# (docs/detector.md, "Against the targets": a dark quadcopter on dark grass).
CONTRAST_EDGES = (0.0, 15.0, 30.0, 60.0, 256.0)
CONTRAST_RANGE_M = (8.0, 20.0)


def drone_contrast(gray, box):
    """gray: H x W luma; box: (x0, y0, x1, y1) pixels. The gap between the drone box's darkest
    tenth (a quadcopter's body and arms) and the median of a ring around it one box wide (at
    least 4 px)."""
    h, w = gray.shape
    x0, y0 = max(0, int(round(box[0]))), max(0, int(round(box[1])))
    x1, y1 = min(w - 1, max(int(round(box[2])), x0 + 1)), min(h - 1, max(int(round(box[3])), y0 + 1))
    pad = max(4, x1 - x0)
    X0, Y0, X1, Y1 = max(0, x0 - pad), max(0, y0 - pad), min(w, x1 + pad + 1), min(h, y1 + pad + 1)
    around = np.ones((Y1 - Y0, X1 - X0), bool)
    around[y0 - Y0:y1 - Y0 + 1, x0 - X0:x1 - X0 + 1] = False
    inner = gray[y0:y1 + 1, x0:x1 + 1]
    return float(abs(np.percentile(inner, 10) - np.median(gray[Y0:Y1, X0:X1][around])))


def recall_by_contrast(hit, ranges, contrast):
    """[lo, hi, frames, recall] per contrast bin, over the sweep's frames at CONTRAST_RANGE_M."""
    near = (ranges >= CONTRAST_RANGE_M[0]) & (ranges <= CONTRAST_RANGE_M[1])
    out = []
    for lo, hi in zip(CONTRAST_EDGES[:-1], CONTRAST_EDGES[1:]):
        m = near & (contrast >= lo) & (contrast < hi)
        out.append([lo, hi, int(m.sum()), float(hit[m].mean()) if m.any() else None])
    return out


def window_sweep(a, images, ranges, gts, sweep, prefix):
    """The sweep as the firmware sees a tracked target: a window of the model's input size cut
    from the full-resolution frame around where guidance predicts it, off by up to 48 x 36 px
    (the prediction's error), so the drone shows at the camera's own pixels (twice those of a
    320x240 whole-frame view, 1.43 times those of 448x336). With --window-zoom under 1 the
    window is larger by 1 / zoom and the detector shrinks it to its input, as the firmware does
    under DET_WIN_ZOOM (firmware/detect/WindowSchedule.cpp, the same rounding)."""
    model_w, model_h = model_input(a.model)
    zoom = a.window_zoom if 0.0 < a.window_zoom < 1.0 else 1.0
    win_w, win_h = int(model_w / zoom + 0.5) & ~1, int(model_h / zoom + 0.5)
    rng = np.random.default_rng(7)
    out_dir = os.path.join(a.out, f"{prefix}-window")
    os.makedirs(out_dir, exist_ok=True)
    crops, crop_gts = [], []
    for i, (f, g) in enumerate(zip(images, gts)):
        im = Image.open(f).convert("RGB")
        w, h = im.size
        if w < model_w or h < model_h or len(g) == 0:
            continue
        ww, wh = min(win_w, w & ~1), min(win_h, h)  # never past the frame, as in the firmware
        px = g[0] * np.array([w, h, w, h])
        cx = 0.5 * (px[0] + px[2]) + rng.uniform(-48, 48)
        cy = 0.5 * (px[1] + px[3]) + rng.uniform(-36, 36)
        x0 = int(np.clip(round(cx - ww / 2), 0, w - ww)) & ~1
        y0 = int(np.clip(round(cy - wh / 2), 0, h - wh))
        box = (px - np.array([x0, y0, x0, y0])) / np.array([ww, wh, ww, wh])
        path = os.path.join(out_dir, f"{i:06d}.png")
        im.crop((x0, y0, x0 + ww, y0 + wh)).save(path)
        crops.append((i, path))
        crop_gts.append(np.clip(box, 0.0, 1.0).reshape(1, 4))
    if not crops:
        return
    preds = run_detect(a.detect, a.model, "int8", [p for _, p in crops], os.path.join(a.out, f"{prefix}-window-int8.jsonl"), 0.05)
    idx = np.array([i for i, _ in crops])
    for iou_thr in (0.5, 0.3):
        sweep_bins(recall_at(preds, crop_gts, a.threshold, iou_thr), ranges[idx], sweep, f"int8_window_iou{iou_thr}")


SWEEP_KEY, ENCOUNTER_KEY = "range_sweep_0.35m", "encounter_sweep_0.35m"


def score_sweep(a, engines, folder, prefix, truth):
    """Recall against range over one kestrel-range-sweep folder, whole frame per engine (and by
    contrast), and through the target window (int8)."""
    rows = list(csv.DictReader(open(os.path.join(folder, "sweep.csv"))))
    images = [os.path.join(folder, r["file"]) for r in rows]
    ranges = np.array([float(r["range_m"]) for r in rows])
    gts, _ = truth(images)
    sweep = {"frames": len(rows), "bins_m": []}
    boxes_px = [[float(r[k]) for k in ("x0_px", "y0_px", "x1_px", "y1_px")] for r in rows]
    contrast = np.array([drone_contrast(np.asarray(Image.open(p).convert("L"), np.float32), b)
                         for p, b in zip(images, boxes_px)])
    for eng in engines:
        preds = run_detect(a.detect, a.model, eng, images, os.path.join(a.out, f"{prefix}-{eng}.jsonl"), 0.05)
        for iou_thr in (0.5, 0.3):
            hit = recall_at(preds, gts, a.threshold, iou_thr)
            sweep_bins(hit, ranges, sweep, f"{eng}_iou{iou_thr}")
            if iou_thr == 0.5:
                sweep[f"{eng}_iou0.5_by_contrast"] = recall_by_contrast(hit, ranges, contrast)
    if "int8" in engines:
        window_sweep(a, images, ranges, gts, sweep, prefix)
    return sweep


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--model", required=True)
    p.add_argument("--detect", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--synthetic", default="")
    p.add_argument("--real", default="")
    p.add_argument("--sweep", default="")
    p.add_argument("--encounter-sweep", default="")
    p.add_argument("--limit", type=int, default=0)
    p.add_argument("--threshold", type=float, default=0.5)
    p.add_argument("--engines", default="int8,opencv")
    p.add_argument("--window-zoom", type=float, default=1.0,
                   help="the scale the target window shows the camera's pixels at (DET_WIN_ZOOM)")
    p.add_argument("--update-manifest", action="store_true")
    a = p.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    engines = a.engines.split(",")
    sets = {}
    if a.synthetic:
        lst = [os.path.join(a.synthetic, l.strip()) for l in open(os.path.join(a.synthetic, "test.txt")) if l.strip()]
        sets["synthetic_test"] = lst[:a.limit] if a.limit else lst
    if a.real and os.path.isdir(os.path.join(a.real, "images")):
        sets["real_test"] = sorted(os.path.join(a.real, "images", n) for n in os.listdir(os.path.join(a.real, "images"))
                                   if n.startswith("test_"))
    def truth(images):
        """Drone and bird boxes (corners) of each image, its label file read once."""
        objects = [labels.read_yolo(labels.label_path(f), with_class=True) for f in images]
        return ([labels.corners(o[o[:, 4] == c, :4]) for o in objects] for c in (labels.DRONE, labels.BIRD))

    results = {"model": os.path.basename(a.model), "threshold": a.threshold}
    curves = {}
    for name, images in sets.items():
        gts, birds = truth(images)
        for eng in engines:
            preds = run_detect(a.detect, a.model, eng, images, os.path.join(a.out, f"{name}-{eng}.jsonl"), 0.05)
            results.setdefault(name, {})[eng] = split_metrics(preds, gts)
            sc, tp, total = metrics.match_scores(preds, gts, 0.5)
            curves[(name, eng)] = metrics.pr_curve(sc, tp, total)
            results[name][eng]["false_alarms"] = false_alarms(preds, gts, birds, a.threshold)
    for folder, key, prefix in ((a.sweep, SWEEP_KEY, "sweep"), (a.encounter_sweep, ENCOUNTER_KEY, "encounter")):
        if folder:
            results[key] = score_sweep(a, engines, folder, prefix, truth)
    with open(os.path.join(a.out, "metrics.json"), "w") as f:
        json.dump(results, f, indent=2)
    plots(a.out, curves, results)
    if a.update_manifest:
        man = a.model.rsplit(".", 1)[0] + ".manifest.json"
        m = json.load(open(man))
        m["metrics"] = results
        with open(man, "w") as f:
            json.dump(m, f, indent=2)
    print_summary(results)
    return 0


def plots(out, curves, results):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if curves:
        fig, ax = plt.subplots(figsize=(6, 4.5))
        for (name, eng), (prec, rec, _) in curves.items():
            ax.plot(rec, prec, label=f"{name} {eng} (AP50 {results[name][eng]['map50']:.3f})")
        ax.set_xlabel("recall")
        ax.set_ylabel("precision")
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1.02)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower left")
        ax.set_title("kestrel detector, IoU 0.5")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "pr.png"), dpi=110)
        plt.close(fig)
    for key, name in ((SWEEP_KEY, "recall_vs_range.png"), (ENCOUNTER_KEY, "recall_vs_range_encounter.png")):
        if results.get(key):
            plot_sweep(plt, results[key], results["threshold"], os.path.join(out, name))


def plot_sweep(plt, sw, threshold, path):
    fig, ax = plt.subplots(figsize=(6, 4))
    for key, style in (("int8_iou0.5", "-o"), ("int8_iou0.3", "--o"), ("opencv_iou0.5", "-s"),
                       ("int8_window_iou0.5", "-^")):
        if key in sw:
            per = sw[key]
            mid = [(b[0] + b[1]) / 2 for b in per]
            line, = ax.plot(mid, [b[3] for b in per], style, ms=3, label=key.replace("_", " "))
            if all(len(b) >= 6 for b in per):  # the 95 % interval of each bin's recall
                ax.fill_between(mid, [b[4] for b in per], [b[5] for b in per], color=line.get_color(), alpha=0.12, lw=0)
    ax.axhline(0.9, color="grey", lw=0.8, ls=":")
    ax.set_xlabel("range to a 0.35 m quadcopter (m)")
    ax.set_ylabel(f"detection probability (score >= {threshold})")
    ax.set_ylim(0, 1.02)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def print_summary(r):
    for name in ("synthetic_test", "real_test"):
        for eng, m in r.get(name, {}).items():
            sizes = ", ".join(f"{k}: {v['map50']:.3f} ({v['boxes']})" for k, v in m["by_size"].items())
            print(f"eval: {name} {eng}: mAP@0.5 {m['map50']:.3f}, mAP@0.5:0.95 {m['map50_95']:.3f} "
                  f"on {m['images']} images / {m['boxes']} boxes; by size {sizes}")
            for k, v in m.get("by_frame_edge", {}).items():
                sizes = ", ".join(f"{s}: {b['map50']:.3f} ({b['boxes']})" for s, b in v["by_size"].items())
                print(f"eval: {name} {eng}: {k}: mAP@0.5 {v['map50']:.3f} ({v['boxes']}); by size {sizes}")
                if "by_fine_size" in v:
                    fine = ", ".join(f"{s} px: {b['map50']:.3f} ({b['boxes']})" for s, b in v["by_fine_size"].items())
                    print(f"eval: {name} {eng}: {k}, by box side: {fine}")
            fa = m.get("false_alarms")
            if fa:
                taken = "-" if fa["birds_taken_for_drones"] is None else f"{fa['birds_taken_for_drones']:.3f}"
                print(f"eval: {name} {eng}: drone boxes >= {fa['threshold']} on no drone per 100 frames: "
                      f"{fa['on_bird_per_100_frames']:.2f} on a bird, {fa['on_nothing_per_100_frames']:.2f} on nothing; "
                      f"birds taken for drones {taken} of {fa['birds']}")
    for key in (SWEEP_KEY, ENCOUNTER_KEY):
        sw = r.get(key) or {}
        for eng in ("int8", "opencv", "int8_window"):
            if f"{eng}_iou0.5_recall_to_20m" not in sw:
                continue
            near = (sw[f"{eng}_iou0.5_recall_to_20m"], sw[f"{eng}_iou0.3_recall_to_20m"])
            if key == ENCOUNTER_KEY:  # where a collision course is first seen
                far = (sw[f"{eng}_iou0.5_recall_20_to_40m"], sw[f"{eng}_iou0.3_recall_20_to_40m"])
                print(f"eval: encounter sweep {eng}: recall (score >= {r['threshold']}) at 20-40 m, IoU >= 0.5 "
                      f"{far[0]:.3f}, IoU >= 0.3 {far[1]:.3f}; nearer, to 20 m {near[0]:.3f} / {near[1]:.3f}")
                continue
            print(f"eval: sweep {eng}: recall (score >= {r['threshold']}, IoU >= 0.5) 1-20 m {near[0]:.3f}, "
                  f">= 0.9 out to {sw[f'{eng}_iou0.5_reach_0.9_m']:.0f} m; "
                  f"IoU >= 0.3: {near[1]:.3f}, out to {sw[f'{eng}_iou0.3_reach_0.9_m']:.0f} m")
            print(f"eval: sweep {eng}: per 2 m bin to 20 m, IoU >= 0.5, recall (95 % interval, frames): " + ", ".join(
                f"{b[0]:.0f}-{b[1]:.0f}: {b[3]:.3f} ({b[4]:.2f}-{b[5]:.2f}, {b[2]})"
                for b in sw[f"{eng}_iou0.5"] if b[1] <= 20.0 and len(b) >= 6))
            bins = sw.get(f"{eng}_iou0.5_by_contrast")
            if bins:
                print(f"eval: sweep {eng}: recall at {CONTRAST_RANGE_M[0]:.0f}-{CONTRAST_RANGE_M[1]:.0f} m by the drone's "
                      "contrast with its surround (luma levels): " + ", ".join(
                          f"{lo:.0f}-{hi:.0f}: " + ("-" if v is None else f"{v:.3f}") + f" ({n})" for lo, hi, n, v in bins))


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
