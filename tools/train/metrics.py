# SPDX-License-Identifier: MIT
"""Detection metrics: COCO-style average precision (101-point interpolation) at one or many
IoU thresholds, by box-size bucket, and the precision-recall curve. Boxes are x0, y0, x1, y1
in any one unit per image; ground truth per image as an (n, 4) array."""
import numpy as np

# Buckets on the box side (sqrt of area) in pixels at 320x240, half the camera's 640x480, whatever
# the model's input (tools/eval/eval.py REF_W, REF_H): the small ones are
# what a forward camera sees of a distant drone.
SIZE_BUCKETS_PX = [("tiny <8", 0, 8), ("small 8-16", 8, 16), ("medium 16-48", 16, 48),
                   ("large >=48", 48, 1e9)]


def iou_matrix(a, b):
    if len(a) == 0 or len(b) == 0:
        return np.zeros((len(a), len(b)))
    ix = np.clip(np.minimum(a[:, None, 2], b[None, :, 2]) - np.maximum(a[:, None, 0], b[None, :, 0]), 0, None)
    iy = np.clip(np.minimum(a[:, None, 3], b[None, :, 3]) - np.maximum(a[:, None, 1], b[None, :, 1]), 0, None)
    inter = ix * iy
    area = lambda x: (x[:, 2] - x[:, 0]) * (x[:, 3] - x[:, 1])
    return inter / (area(a)[:, None] + area(b)[None, :] - inter + 1e-12)


def match_scores(preds, gts, iou_thr, gt_mask=None):
    """preds: per image (boxes (n, 4), scores (n,)); gts: per image (m, 4).
    gt_mask: per image (m,) bool, the ground truth that counts (others are ignored: a detection
    on them is neither true nor false). Returns (scores, is_true) over all kept detections and
    the number of counted ground-truth boxes."""
    all_scores, all_tp, total = [], [], 0
    for i, ((pb, ps), gb) in enumerate(zip(preds, gts)):
        mask = np.ones(len(gb), bool) if gt_mask is None else gt_mask[i]
        total += int(mask.sum())
        order = np.argsort(-ps)
        pb, ps = pb[order], ps[order]
        iou = iou_matrix(pb, gb)
        used = np.zeros(len(gb), bool)
        for k in range(len(pb)):
            j = -1
            if len(gb):
                cand = np.where(~used & (iou[k] >= iou_thr))[0]
                if len(cand):
                    j = cand[np.argmax(iou[k, cand])]
            if j >= 0:
                used[j] = True
                if mask[j]:
                    all_scores.append(ps[k])
                    all_tp.append(True)
            else:
                all_scores.append(ps[k])
                all_tp.append(False)
    return np.array(all_scores), np.array(all_tp, bool), total


def pr_curve(scores, tp, total):
    order = np.argsort(-scores)
    tp = tp[order]
    ctp = np.cumsum(tp)
    cfp = np.cumsum(~tp)
    recall = ctp / max(total, 1)
    precision = ctp / np.maximum(ctp + cfp, 1)
    return precision, recall, scores[order]


def average_precision(preds, gts, iou_thr=0.5, gt_mask=None):
    scores, tp, total = match_scores(preds, gts, iou_thr, gt_mask)
    if total == 0:
        return float("nan")
    if len(scores) == 0:
        return 0.0
    precision, recall, _ = pr_curve(scores, tp, total)
    # monotone envelope, sampled at 101 recall points (COCO)
    env = np.maximum.accumulate(precision[::-1])[::-1]
    ap = 0.0
    for r in np.linspace(0, 1, 101):
        k = np.searchsorted(recall, r, side="left")
        ap += env[k] if k < len(env) else 0.0
    return ap / 101.0


def map_coco(preds, gts, gt_mask=None):
    """Mean AP over IoU 0.50:0.05:0.95."""
    return float(np.mean([average_precision(preds, gts, t, gt_mask) for t in np.arange(0.5, 0.96, 0.05)]))


# Finer buckets under 8 px, where a drone fades out of what the model can resolve; 8 px and up
# in one.
FINE_BUCKETS_PX = [("<2", 0, 2), ("2-3", 2, 3), ("3-4", 3, 4), ("4-5", 4, 5), ("5-6", 5, 6), ("6-8", 6, 8),
                   (">=8", 8, 1e9)]


def size_masks(gts, width_px, height_px, buckets=SIZE_BUCKETS_PX):
    """Per bucket: per image a mask of its ground truth whose side falls in the bucket."""
    out = {}
    for name, lo, hi in buckets:
        masks = []
        for g in gts:
            side = np.sqrt(np.maximum((g[:, 2] - g[:, 0]) * width_px, 0) * np.maximum((g[:, 3] - g[:, 1]) * height_px, 0))
            masks.append((side >= lo) & (side < hi))
        out[name] = masks
    return out


def edge_masks(gts, width_px, height_px, margin_px=0.5):
    """Per image, a mask of its ground truth cut by the frame: within margin_px (model-input
    pixels) of an edge. The synthetic dump puts a drone's centre anywhere in view, so a near
    drone is often mostly outside the frame; its label is what is left in view, down to a
    sliver one pixel high."""
    mx, my = margin_px / width_px, margin_px / height_px
    return [(g[:, 0] < mx) | (g[:, 1] < my) | (g[:, 2] > 1.0 - mx) | (g[:, 3] > 1.0 - my) for g in gts]
