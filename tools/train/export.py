#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Turns a trained float detector into the engine's int8 blob, its ONNX twin and a manifest.

Quantisation follows the engine's arithmetic (vision/README.md) exactly, the way TFLite's
post-training calibration does: batch norm folded into the convolutions; weights int8 per
output channel, symmetric; activations int8 per tensor from the ranges seen on calibration
frames (ReLU6 tensors keep zero point -128 and cover [0, min(6, observed max)]); int32 biases
at the accumulator's scale; requantisation multipliers as Q31 + shift; residual adds at a
common 2^20 point. The heads of one kind share one quantisation, so their concat is a copy.

The blob runs at net.DEPLOY_H x DEPLOY_W by default (--input HxW): the same weights over more
of the camera's pixels than they trained on, with the anchors laid on that input's grid at the
pixel sizes they were fitted at, and calibration frames resized as the engine resizes them.

  export.py --checkpoint final.pt --calibration DIR (a simulator dump) [--real DIR] --out DIR
            [--name N] [--input 336x448] [--calibration-tail 1e-5]
"""
import argparse
import hashlib
import json
import os
import sys

import numpy as np
import torch

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "..", "model"))
import data  # noqa: E402
import kmodel  # noqa: E402
import net as netmod  # noqa: E402
import onnx_export  # noqa: E402

CALIBRATION_FRAMES = 96
# A calibration tail is for a few outliers: at 1e-3 it clips the values that matter (docs/detector.md).
MAX_CALIBRATION_TAIL = 0.01
INPUT_SCALE, INPUT_ZP = 1.0 / 128.0, 0


class Graph:
    def __init__(self):
        self.tensors, self.layers, self.macs = [], [], 0

    def tensor(self, h, w, c, scale, zp):
        self.tensors.append((h, w, c, float(scale), int(zp), 0.0))
        return len(self.tensors) - 1


def fold(conv):
    """(weights (O, I/g, k, k), bias (O,)) with batch norm folded in, float64."""
    w = conv.conv.weight.detach().double()
    b = conv.conv.bias.detach().double() if conv.conv.bias is not None else torch.zeros(w.shape[0], dtype=torch.float64)
    if conv.bn is not None:
        bn = conv.bn
        g = bn.weight.detach().double() / torch.sqrt(bn.running_var.double() + bn.eps)
        w = w * g.view(-1, 1, 1, 1)
        b = (b - bn.running_mean.double()) * g + bn.bias.detach().double()
    return w, b


def linear_quant(lo, hi):
    lo, hi = min(lo, 0.0), max(hi, 0.0)
    scale = max(hi - lo, 1e-6) / 255.0
    zp = int(np.clip(round(-128 - lo / scale), -128, 127))
    return scale, zp


def check_tail(tail):
    """The calibration tail, or ValueError when it is no share Calibration takes."""
    if not 0.0 <= tail < MAX_CALIBRATION_TAIL:
        raise ValueError(f"calibration tail {tail}: it must lie in [0, {MAX_CALIBRATION_TAIL})")
    return tail


def largest(kept, values, k):
    """The k largest of the values kept so far and of the new ones, largest first."""
    both = torch.cat([kept, torch.topk(values, min(k, values.numel())).values])
    return torch.topk(both, min(k, both.numel())).values


class Calibration:
    """Per recorded tensor id: the (lo, hi) range over the calibration frames. With tail > 0,
    each tensor inside the network gives up that share of its values at each end: lo and hi are
    the order statistics there, so one outlying activation does not coarsen the int8 step of
    every other. The heads keep their whole range; a clipped box offset moves a box."""

    def __init__(self, model, pixels, tail=0.0):
        check_tail(tail)
        self.lo, self.hi = {}, {}
        low, high = {}, {}  # per tensor id: its k smallest / largest values so far
        model.eval()
        with torch.no_grad():
            for i in range(0, len(pixels), 16):
                x = torch.from_numpy(data.to_input(np.asarray(pixels[i:i + 16])))
                with netmod.Recorder() as rec:
                    model(x)
                heads = {t for pair in rec.heads for t in pair}
                for t, v in enumerate(rec.values):
                    flat = v.flatten()
                    k = 1 if t in heads else max(1, int(tail * len(pixels) * v[0].numel()))
                    high[t] = largest(high.get(t, flat[:0]), flat, k)
                    low[t] = -largest(-low.get(t, flat[:0]), -flat, k)
        for t in high:
            self.lo[t], self.hi[t] = float(low[t][-1]), float(high[t][-1])
        self.rec = rec  # the graph (the same every pass)


def build_graph(model, cal):
    rec = cal.rec
    g = Graph()
    tid = {}
    shape = lambda t: tuple(rec.values[t].shape[1:])  # C, H, W
    c, h, w = shape(rec.input_id)
    tid[rec.input_id] = g.tensor(h, w, c, INPUT_SCALE, INPUT_ZP)
    head_outputs = {b for b, _ in rec.heads} | {s for _, s in rec.heads}
    # heads of one kind share a quantisation (a copy-only concat)
    shared = {}
    for kind, ids in (("box", [b for b, _ in rec.heads]), ("score", [s for _, s in rec.heads])):
        q = linear_quant(min(cal.lo[t] for t in ids), max(cal.hi[t] for t in ids))
        for t in ids:
            shared[t] = q
    for node in rec.nodes:
        out = node["output"]
        c, h, w = shape(out)
        if node["kind"] == "add":
            a, b = (tid[t] for t in node["inputs"])
            so, zo = linear_quant(cal.lo[out], cal.hi[out])
            y = g.tensor(h, w, c, so, zo)
            sa, sb = g.tensors[a][3], g.tensors[b][3]
            left, twice = 20, 2.0 * max(sa, sb)
            q = [left]
            for real in (sa / twice, sb / twice, twice / ((1 << left) * so)):
                q.extend(kmodel.quantize_multiplier(real))
            g.layers.append(dict(op=kmodel.OP_ADD, inputs=[a, b], output=y, act=(-128, 127), quant=q))
            tid[out] = y
            continue
        if node["kind"] == "upsample2":  # copies: the input's quantisation
            x = tid[node["inputs"][0]]
            _, _, _, sx, zx, _ = g.tensors[x]
            y = g.tensor(h, w, c, sx, zx)
            g.layers.append(dict(op=kmodel.OP_UPSAMPLE, inputs=[x], output=y, act=(-128, 127)))
            tid[out] = y
            continue
        m = node["module"]
        x = tid[node["inputs"][0]]
        s_in = g.tensors[x][3]
        if m.relu6:
            top = min(6.0, max(cal.hi[out], 1e-3))
            so, zo = top / 255.0, -128
            act = (-128, min(127, -128 + int(round(6.0 / so))))
        elif out in head_outputs:
            (so, zo), act = shared[out], (-128, 127)
        else:
            (so, zo), act = linear_quant(cal.lo[out], cal.hi[out]), (-128, 127)
        y = g.tensor(h, w, c, so, zo)
        wf, bf = fold(m)
        s_w = wf.abs().reshape(wf.shape[0], -1).max(1).values.clamp(min=1e-12) / 127.0
        wq = torch.clamp(torch.round(wf / s_w.view(-1, 1, 1, 1)), -127, 127).to(torch.int8)
        if m.depthwise:      # (C, 1, k, k) -> HWC
            flat = wq[:, 0].permute(1, 2, 0).contiguous()
        else:                # OIHW -> OHWI
            flat = wq.permute(0, 2, 3, 1).contiguous()
        acc_scale = s_in * s_w
        bias = [int(v) for v in torch.round(bf / acc_scale).clamp(-(1 << 30), 1 << 30).tolist()]
        mults, shifts = [], []
        for r in (acc_scale / so).tolist():
            mm, sh = kmodel.quantize_multiplier(r)
            mults.append(mm)
            shifts.append(sh)
        dot = m.k * m.k * (1 if m.depthwise else g.tensors[x][2])
        g.macs += h * w * c * dot
        g.layers.append(dict(op=kmodel.OP_DW if m.depthwise else kmodel.OP_CONV, kernel=m.k,
                             stride=m.stride, inputs=[x], output=y, act=act,
                             weights=flat.numpy().tobytes(), bias=bias, quant=mults + shifts))
        tid[out] = y
    boxes, scores = [], []
    for (b, s) in rec.heads:
        for t, width, dest in ((b, 4, boxes), (s, len(netmod.CLASSES), scores)):
            h, w, c, sc, zp, _ = g.tensors[tid[t]]
            r = g.tensor(h * w * c // width, 1, width, sc, zp)
            g.layers.append(dict(op=kmodel.OP_RESHAPE, inputs=[tid[t]], output=r, act=(-128, 127)))
            dest.append(r)
    outs = []
    for parts in (boxes, scores):
        rows = sum(g.tensors[p][0] for p in parts)
        _, _, cols, sc, zp, _ = g.tensors[parts[0]]
        y = g.tensor(rows, 1, cols, sc, zp)
        q = []
        for _ in parts:
            q.extend(kmodel.quantize_multiplier(1.0))
        g.layers.append(dict(op=kmodel.OP_CONCAT, inputs=parts, output=y, act=(-128, 127), quant=q, axis=0))
        outs.append(y)
    return g, tid[rec.input_id], outs[0], outs[1]


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def calibration_pixels(synthetic_cached, real_cached=None, input_hw=(netmod.INPUT_H, netmod.INPUT_W)):
    """CALIBRATION_FRAMES frames: the first synthetic training frames and, when the real set is
    there, its share of real ones spread evenly over its train split (its frames come in runs
    from few videos). Ranges seen only on synthetic frames clipped real activations: int8 lost
    3.9 points of real mAP@0.5 to FP32 that way (tools/train/README.md). At the training size
    they come from the cache; at any other they are decoded again as the engine resizes."""
    n_real = int(round(CALIBRATION_FRAMES * data.REAL_FRACTION)) if real_cached is not None and len(real_cached) else 0
    n_syn = min(CALIBRATION_FRAMES - n_real, len(synthetic_cached))
    picks = [(synthetic_cached, np.arange(n_syn))]
    if n_real:
        picks.append((real_cached, np.linspace(0, len(real_cached) - 1, n_real).round().astype(int)))
    if tuple(input_hw) == (netmod.INPUT_H, netmod.INPUT_W):
        frames = [np.asarray(c.pixels[i]) for c, i in picks]
    else:
        frames = [np.stack([data.decode_as_engine(c.paths[k], *input_hw) for k in i]) for c, i in picks]
    return np.concatenate(frames), n_real


def parse_input(text):
    """'336x448' (height x width) -> (336, 448)."""
    h, w = (int(v) for v in text.lower().split("x"))
    if not (16 <= h <= 1024 and 16 <= w <= 1024):
        raise ValueError(f"input {text}: each side 16..1024 px")
    return h, w


def export_from(checkpoint, calibration_cached, out_dir, name="kestrel-drone", real_cached=None,
                input_hw=(netmod.DEPLOY_H, netmod.DEPLOY_W), tail=0.0):
    ck = torch.load(checkpoint)
    model = netmod.Detector(**netmod.layout_of(ck))
    model.load_state_dict(ck["model"])
    model.eval()
    pixels, n_real = calibration_pixels(calibration_cached, real_cached, input_hw)
    n = len(pixels)
    cal = Calibration(model, pixels, tail)
    g, inp, box, score = build_graph(model, cal)
    import anchors as anc
    # The anchors keep the pixel sizes they were fitted at: a convolution sees a drone by its
    # pixels, whatever share of the frame those are.
    table = anc.build(model, ck["shapes"], *input_hw)
    anchors = [tuple(float(v) for v in a) for a in table]
    assert len(anchors) == g.tensors[box][0], (len(anchors), g.tensors[box][0])
    blob = kmodel.serialise(g, inp, box, score, anchors, netmod.CLASSES)
    os.makedirs(out_dir, exist_ok=True)
    paths = {k: os.path.join(out_dir, f"{name}.{k}") for k in ("kmodel", "onnx")}
    with open(paths["kmodel"], "wb") as f:
        f.write(blob)
    with open(paths["onnx"], "wb") as f:
        f.write(onnx_export.export(g, inp, box, score))
    summary = ck.get("summary", {})
    manifest = {
        "name": name,
        "format": "kestrel int8 blob v1 (vision/ModelFormat.hpp)",
        "files": {os.path.basename(p): {"sha256": sha256(p), "bytes": os.path.getsize(p)} for p in paths.values()},
        "input": {"height": input_hw[0], "width": input_hw[1], "channels": 3, "order": "RGB",
                  "mean": 127.5, "std": 127.5, "int8_scale": INPUT_SCALE, "int8_zero_point": INPUT_ZP,
                  "resize": f"whole frame, bilinear, to {input_hw[1]}x{input_hw[0]}",
                  "trained_at": {"height": netmod.INPUT_H, "width": netmod.INPUT_W}},
        "anchors": {"count": len(anchors), "per_cell": netmod.ANCHORS_PER_CELL,
                    "maps": [list(m[:2]) for m in anc.map_geometry(model, *input_hw)],
                    "shapes_px_w_h": ck["shapes"], "variances": list(kmodel.VARIANCES)},
        "classes": [{"name": c, "width_m": w, "height_m": h} for c, w, h in netmod.CLASSES],
        "macs_per_frame": g.macs,
        "layers": len(g.layers),
        "calibration_frames": n,
        "calibration_real_frames": n_real,
        "training": summary,
        "metrics": {},
    }
    if tail > 0:  # absent at the default, so the committed blob's manifest reads as before
        manifest["calibration_tail"] = tail
    with open(os.path.join(out_dir, f"{name}.manifest.json"), "w") as f:
        json.dump(manifest, f, indent=2)
    print(f"export: {paths['kmodel']} ({len(blob)} B, {g.macs / 1e6:.1f} MMAC, {len(g.layers)} layers), {paths['onnx']}")
    return paths


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--checkpoint", required=True)
    p.add_argument("--calibration", required=True, help="simulator dump (its train split)")
    p.add_argument("--real", default="", help="drone-real-a (its train split joins the calibration)")
    p.add_argument("--cache", default="")
    p.add_argument("--out", required=True)
    p.add_argument("--name", default="kestrel-drone")
    p.add_argument("--input", default=f"{netmod.DEPLOY_H}x{netmod.DEPLOY_W}",
                   help="height x width the blob runs at (default %(default)s)")
    p.add_argument("--calibration-tail", type=float, default=0.0,
                   help="share of each inner tensor's calibration values left out of its int8 "
                        "range at each end (default %(default)s: the whole range)")
    a = p.parse_args(argv)
    try:
        check_tail(a.calibration_tail)
    except ValueError as e:
        p.error(str(e))
    input_hw = parse_input(a.input)
    cached = data.Cached(*data.synthetic_split(a.calibration, "train"), a.cache or os.path.join(a.out, "cache"), "syn-train")
    real = None
    if a.real and os.path.isdir(os.path.join(a.real, "images")):
        real = data.Cached(*data.real_split(a.real, "train"), a.cache or os.path.join(a.out, "cache"), "real-train")
    export_from(a.checkpoint, cached, a.out, a.name, real, input_hw, a.calibration_tail)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
