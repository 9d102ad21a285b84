# SPDX-License-Identifier: MIT
"""Anchor boxes: centres where each feature-map cell really looks (TF SAME padding shifts the
grid by the padding placed before), shapes fitted to the training boxes by k-means in log size.
Order and layout are the blob's: per map, for each row, each column, each of the cell's shapes:
(cy, cx, h, w) normalised to the input."""

import numpy as np
import torch

import net as netmod

VARIANCES = (0.1, 0.1, 0.2, 0.2)
# Box side (sqrt of area, input pixels) each map is responsible for; the last is open-ended.
# Five maps from stride 8, six with the stride-4 head (net.Detector fine_head).
LEVEL_EDGES_PX = {5: [0, 18, 40, 90, 160, 1e9], 6: [0, 8, 18, 40, 90, 160, 1e9]}
DEFAULT_SHAPES_PX = [[(5, 8), (9, 14), (14, 22)], [(16, 26), (24, 38), (34, 34)],
                     [(40, 60), (60, 90), (80, 80)], [(90, 140), (130, 190), (160, 160)],
                     [(170, 230), (220, 300), (240, 240)]]
DEFAULT_FINE_SHAPES_PX = [[(3, 2), (5, 3), (7, 5)]]


def map_geometry(detector, h=netmod.INPUT_H, w=netmod.INPUT_W):
    """For each head tap: (rows, cols, (ay, by), (ax, bx)) with the input-pixel index of cell i
    being a*i + b, composed layer by layer from kernel, stride and leading pad."""
    with torch.no_grad(), netmod.Recorder() as rec:
        detector.eval()
        detector(torch.zeros(1, 3, h, w))
    geo = {rec.input_id: ((1.0, 0.0), (1.0, 0.0))}
    for node in rec.nodes:
        src = geo[node["inputs"][0]]
        if node["kind"] == "add":
            geo[node["output"]] = src
            continue
        if node["kind"] == "upsample2":  # cell j of the doubled map repeats cell j // 2
            geo[node["output"]] = tuple((a / 2.0, b - a / 4.0) for a, b in src)
            continue
        m = node["module"]
        ih, iw = rec.values[node["inputs"][0]].shape[-2:]
        out = []
        for (a, b), n in zip(src, (ih, iw)):
            o = (n + m.stride - 1) // m.stride
            before = max(0, (o - 1) * m.stride + m.k - n) // 2
            out.append((a * m.stride, b + a * ((m.k - 1) / 2.0 - before)))
        geo[node["output"]] = tuple(out)
    taps = []
    for box_id, _ in rec.heads:
        # the head's tap is the input of its depthwise: find the box head's first node
        first = next(n for n in rec.nodes if n["output"] == box_id)
        dw = next(n for n in rec.nodes if n["output"] == first["inputs"][0])
        t = dw["inputs"][0]
        rows, cols = rec.values[t].shape[-2:]
        taps.append((rows, cols, geo[t][0], geo[t][1]))
    return taps


def fit_shapes(boxes_px, per_cell=netmod.ANCHORS_PER_CELL, seed=0, maps=5):
    """boxes_px: (n, 2) widths, heights in input pixels. Per level, k-means on log(w), log(h);
    a level with too few boxes keeps its default shapes. Returns [[(w, h)] * per_cell] per level."""
    rng = np.random.default_rng(seed)
    side = np.sqrt(boxes_px[:, 0] * boxes_px[:, 1])
    edges = LEVEL_EDGES_PX[maps]
    defaults = (DEFAULT_FINE_SHAPES_PX if maps == 6 else []) + DEFAULT_SHAPES_PX
    shapes = []
    for lvl in range(len(edges) - 1):
        sel = boxes_px[(side >= edges[lvl]) & (side < edges[lvl + 1])]
        if len(sel) < 20 * per_cell:
            shapes.append([tuple(s) for s in defaults[lvl]])
            continue
        pts = np.log(np.maximum(sel, 1.0))
        centres = pts[rng.choice(len(pts), per_cell, replace=False)]
        for _ in range(50):
            d = ((pts[:, None, :] - centres[None]) ** 2).sum(-1)
            near = d.argmin(1)
            centres = np.array([pts[near == k].mean(0) if (near == k).any() else centres[k]
                                for k in range(per_cell)])
        order = np.argsort(centres.sum(1))
        shapes.append([tuple(float(v) for v in np.exp(centres[k])) for k in order])
    return shapes


def build(detector, shapes_px, h=netmod.INPUT_H, w=netmod.INPUT_W):
    """All anchors as an A x 4 float32 array (cy, cx, h, w), normalised."""
    out = []
    for (rows, cols, (ay, by), (ax, bx)), shapes in zip(map_geometry(detector, h, w), shapes_px):
        for i in range(rows):
            for j in range(cols):
                for sw, sh in shapes:
                    out.append(((ay * i + by + 0.5) / h, (ax * j + bx + 0.5) / w, sh / h, sw / w))
    return np.array(out, dtype=np.float32)


def encode(gt_cxcywh, anchors):
    """YOLO gt (n, 4: cx, cy, w, h) matched to anchors (n, 4: cy, cx, h, w) -> (n, 4) targets."""
    v = VARIANCES
    return torch.stack([(gt_cxcywh[:, 1] - anchors[:, 0]) / (anchors[:, 2] * v[0]),
                        (gt_cxcywh[:, 0] - anchors[:, 1]) / (anchors[:, 3] * v[1]),
                        torch.log(gt_cxcywh[:, 3] / anchors[:, 2]) / v[2],
                        torch.log(gt_cxcywh[:, 2] / anchors[:, 3]) / v[3]], 1)


def decode(t, anchors, clip=True):
    """(.., 4) offsets -> (.., 4) boxes x0, y0, x1, y1 normalised (the engine's SsdDecoder).
    clip=False leaves them unclamped to the frame, so a loss on them keeps its gradient."""
    v = VARIANCES
    cy = t[..., 0] * v[0] * anchors[..., 2] + anchors[..., 0]
    cx = t[..., 1] * v[1] * anchors[..., 3] + anchors[..., 1]
    hh = torch.exp(torch.clamp(t[..., 2] * v[2], max=4.0)) * anchors[..., 2]
    ww = torch.exp(torch.clamp(t[..., 3] * v[3], max=4.0)) * anchors[..., 3]
    box = torch.stack([cx - ww / 2, cy - hh / 2, cx + ww / 2, cy + hh / 2], -1)
    return box.clamp(0, 1) if clip else box


def corners(anchors):
    """(cy, cx, h, w) -> (x0, y0, x1, y1)."""
    a = anchors
    return torch.stack([a[:, 1] - a[:, 3] / 2, a[:, 0] - a[:, 2] / 2,
                        a[:, 1] + a[:, 3] / 2, a[:, 0] + a[:, 2] / 2], 1)
