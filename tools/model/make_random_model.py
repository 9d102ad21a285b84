#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes the kestrel int8 model blob (vision/ModelFormat.hpp, version 1) for an SSD-Lite with a
MobileNetV2-style backbone and random weights, so the engine, the bench and the tests have a
model of the real architecture until the trained one lands.

Deterministic: the same --seed gives the same bytes. Standard library only.

  make_random_model.py --blob out.kmodel [--cpp DefaultModel.cpp] [--onnx out.onnx] [--seed 1]
                       [--summary]

--onnx also writes the float ONNX twin of the same graph and weights (onnx_export.py), from the
same run, so the blob and the ONNX cannot drift apart.

Architecture (input 240 rows x 320 columns x 3, RGB):
  conv 3x3/2 -> inverted residual stages (t, c, n, s) of MobileNetV2 at width 0.5 -> 1x1 to 1280
  SSD-Lite heads (depthwise 3x3 + pointwise) on: the expansion of the first stride-16 block
  (30x40, small targets), the expansion of the first 8x10 block's input stage (15x20), the
  last 1x1 (8x10), and four extra stride-2 layers (4x5, 2x3, 1x2, 1x1). Three anchors per cell.
Quantisation is chosen so activations stay mid-range through the random layers: weights are
uniform int8 in [-127, 127], per-channel multipliers aim each layer's accumulator at a spread
of about 25 output steps, ReLU6 tensors use scale 6/255 with zero point -128.
"""
import argparse
import hashlib
import math
import os
import random
import struct
import sys
import zlib

MAGIC = 0x4D54534B
VERSION = 1
HEADER_BYTES = 96
LAYER_RECORD = 52
MAX_MACS = 300_000_000

OP_CONV, OP_DW, OP_ADD, OP_CONCAT, OP_RESHAPE = 1, 2, 3, 4, 5
RELU6_SCALE = 6.0 / 255.0

INPUT_H, INPUT_W = 240, 320
WIDTH = 0.5
# (expansion t, channels c, repeats n, stride s) of MobileNetV2.
STAGES = [(1, 16, 1, 1), (6, 24, 2, 2), (6, 32, 3, 2), (6, 64, 4, 2), (6, 96, 3, 1),
          (6, 160, 3, 2), (6, 320, 1, 1)]
CLASSES = [("background", 0.0, 0.0), ("drone", 0.35, 0.15), ("bird", 0.6, 0.25)]
# Anchor sizes in input pixels per feature map (three per cell: square, wide 2:1, larger
# square); small drones at 10 m span about 8 px, so the first map starts at 12 px.
ANCHOR_PX = [12, 28, 56, 100, 150, 200, 260]
VARIANCES = (0.1, 0.1, 0.2, 0.2)


def make_divisible(v, divisor=8):
    new_v = max(divisor, int(v + divisor / 2) // divisor * divisor)
    return new_v + divisor if new_v < 0.9 * v else new_v


def quantize_multiplier(real):
    """TFLite QuantizeMultiplier: real = mult / 2^31 * 2^shift, mult in [2^30, 2^31)."""
    if real <= 0.0:
        return 0, 0
    frac, exp = math.frexp(real)
    q = int(round(frac * (1 << 31)))
    if q == (1 << 31):
        q //= 2
        exp += 1
    if exp < -31:
        return 0, 0
    return q, min(exp, 30)


class Rng:
    """Only random.Random.random() is promised to repeat across Python versions, so every other
    draw is derived from it here, and bulk weight bytes come from SHA-256 in counter mode."""

    def __init__(self, seed):
        self._r = random.Random(seed)
        self._seed = seed
        self._blocks = 0

    def uniform(self, lo, hi):
        return lo + (hi - lo) * self._r.random()

    def randint(self, lo, hi):
        return lo + min(hi - lo, int(self._r.random() * (hi - lo + 1)))

    def gauss(self, mu, sigma):  # Box-Muller
        u1 = max(self._r.random(), 1e-300)
        return mu + sigma * math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * self._r.random())

    def randbytes(self, n):
        out = bytearray()
        while len(out) < n:
            out += hashlib.sha256(f"kestrel-{self._seed}-{self._blocks}".encode()).digest()
            self._blocks += 1
        return bytes(out[:n])


class Graph:
    def __init__(self, seed):
        self.rng = Rng(seed)
        self.tensors = []  # (h, w, c, scale, zp, spread)
        self.layers = []
        self.macs = 0

    def tensor(self, h, w, c, scale, zp, spread):
        self.tensors.append((h, w, c, scale, zp, spread))
        return len(self.tensors) - 1

    def weights(self, count):
        raw = self.rng.randbytes(count)
        # int8 bytes with -128 mapped to -127: symmetric weights
        return raw.replace(b"\x80", b"\x81")

    def conv(self, x, out_c, kernel=1, stride=1, relu6=True, depthwise=False):
        h, w, in_c, in_scale, _, in_spread = self.tensors[x]
        oh, ow = (h + stride - 1) // stride, (w + stride - 1) // stride
        if depthwise:
            out_c = in_c
        dot = kernel * kernel * (1 if depthwise else in_c)
        if relu6:
            out_scale, out_zp, spread = RELU6_SCALE, -128, 18.0
        else:
            out_scale, out_zp, spread = 0.05 * self.rng.uniform(0.7, 1.4), self.rng.randint(-8, 8), 25.0
        y = self.tensor(oh, ow, out_c, out_scale, out_zp, spread)
        mults, shifts, bias = [], [], []
        for _ in range(out_c):
            real = 25.0 / (math.sqrt(dot) * 73.3 * in_spread) * self.rng.uniform(0.8, 1.25)
            m, s = quantize_multiplier(real)
            mults.append(m)
            shifts.append(s)
            bias.append(int(round(self.rng.gauss(0.0, 0.3 * math.sqrt(dot) * 73.3 * in_spread))))
        count = dot * out_c
        act_min = out_zp if relu6 else -128
        act_max = min(127, out_zp + int(round(6.0 / out_scale))) if relu6 else 127
        self.layers.append(dict(op=OP_DW if depthwise else OP_CONV, kernel=kernel, stride=stride,
                                inputs=[x], output=y, act=(act_min, act_max),
                                weights=self.weights(count), bias=bias, quant=mults + shifts))
        self.macs += oh * ow * out_c * dot
        return y

    def add(self, a, b):
        h, w, c, sa, _, spa = self.tensors[a]
        sb, spb = self.tensors[b][3], self.tensors[b][5]
        real_spread = math.hypot(sa * spa, sb * spb)
        so = real_spread / 25.0
        y = self.tensor(h, w, c, so, self.rng.randint(-4, 4), 25.0)
        left = 20
        twice_max = 2.0 * max(sa, sb)
        q = [left]
        for real in (sa / twice_max, sb / twice_max, twice_max / ((1 << left) * so)):
            q.extend(quantize_multiplier(real))
        self.layers.append(dict(op=OP_ADD, inputs=[a, b], output=y, act=(-128, 127), quant=q))
        return y

    def reshape(self, x, rows, cols):
        h, w, c, s, zp, sp = self.tensors[x]
        assert h * w * c == rows * cols
        y = self.tensor(rows, 1, cols, s, zp, sp)
        self.layers.append(dict(op=OP_RESHAPE, inputs=[x], output=y, act=(-128, 127)))
        return y

    def concat_rows(self, xs):
        rows = sum(self.tensors[x][0] for x in xs)
        cols = self.tensors[xs[0]][2]
        scale = max(self.tensors[x][3] for x in xs)
        y = self.tensor(rows, 1, cols, scale, 0, 25.0)
        q = []
        for x in xs:
            q.extend(quantize_multiplier(self.tensors[x][3] / scale))
        self.layers.append(dict(op=OP_CONCAT, inputs=xs, output=y, act=(-128, 127), quant=q, axis=0))
        return y


def build_backbone(g, x):
    """Returns (taps for the heads, last tensor)."""
    c = make_divisible(32 * WIDTH)
    x = g.conv(x, c, kernel=3, stride=2)
    taps = []
    for t, ch, n, s in STAGES:
        out_c = make_divisible(ch * WIDTH)
        for i in range(n):
            stride = s if i == 0 else 1
            in_c = g.tensors[x][2]
            y = x
            if t != 1:
                y = g.conv(y, in_c * t)  # expansion, 1x1 ReLU6
                # SSD-Lite taps the expansion right before a stride-2 depthwise
                if stride == 2 and g.tensors[y][0] in (30, 15):
                    taps.append(y)
            y = g.conv(y, 0, kernel=3, stride=stride, depthwise=True)
            y = g.conv(y, out_c, relu6=False)  # linear projection
            if stride == 1 and in_c == out_c:
                y = g.add(x, y)
            x = y
    x = g.conv(x, 1280)
    taps.append(x)
    for mid, out in ((128, 256), (64, 128), (64, 128), (32, 64)):
        y = g.conv(x, mid)
        y = g.conv(y, 0, kernel=3, stride=2, depthwise=True)
        x = g.conv(y, out)
        taps.append(x)
    return taps


def anchors_for(h, w, size_px):
    out = []
    shapes = [(size_px, size_px), (size_px * 0.7, size_px * 1.4), (size_px * 1.5, size_px * 1.5)]
    for y in range(h):
        for x in range(w):
            for ah, aw in shapes:
                out.append(((y + 0.5) / h, (x + 0.5) / w, ah / INPUT_H, aw / INPUT_W))
    return out


def build_model(seed):
    g = Graph(seed)
    x = g.tensor(INPUT_H, INPUT_W, 3, 1.0 / 128.0, 0, 40.0)
    taps = build_backbone(g, x)
    assert len(taps) == len(ANCHOR_PX), [g.tensors[t][:3] for t in taps]
    per_cell, classes = 3, len(CLASSES)
    boxes, scores, anchors = [], [], []
    for tap, size in zip(taps, ANCHOR_PX):
        h, w = g.tensors[tap][:2]
        for kind, width, dest in (("box", 4, boxes), ("score", classes, scores)):
            y = g.conv(tap, 0, kernel=3, depthwise=True)
            y = g.conv(y, per_cell * width, relu6=False)
            dest.append(g.reshape(y, h * w * per_cell, width))
        anchors += anchors_for(h, w, size)
    box = g.concat_rows(boxes)
    score = g.concat_rows(scores)
    assert g.macs <= MAX_MACS, g.macs
    return g, x, box, score, anchors


def serialise(g, inp, box, score, anchors):
    tensors = b"".join(struct.pack("<HHHHfi", h, w, c, 0, s, zp) for h, w, c, s, zp, _ in g.tensors)
    anchor_bytes = b"".join(struct.pack("<ffff", *a) for a in anchors)
    class_bytes = b"".join(struct.pack("<16sff", n.encode(), wm, hm) for n, wm, hm in CLASSES)
    tensor_off = HEADER_BYTES
    layer_off = tensor_off + len(tensors)
    anchor_off = layer_off + LAYER_RECORD * len(g.layers)
    class_off = anchor_off + len(anchor_bytes)
    data = bytearray()
    data_off = class_off + len(class_bytes)
    records = []
    for layer in g.layers:
        def put(blob, align):
            while (data_off + len(data)) % align:
                data.append(0)
            at = data_off + len(data)
            data.extend(blob)
            return at if blob else 0
        wts = layer.get("weights", b"")
        bias = layer.get("bias", [])
        quant = layer.get("quant", [])
        w_at = put(wts, 1)
        b_at = put(struct.pack(f"<{len(bias)}i", *bias), 4)
        q_at = put(struct.pack(f"<{len(quant)}i", *quant), 4)
        ins = layer["inputs"] + [0] * (8 - len(layer["inputs"]))
        records.append(struct.pack("<BBBBBbbB8HHHIIIIII", layer["op"], layer.get("kernel", 0),
                                   layer.get("stride", 0), len(layer["inputs"]),
                                   layer.get("axis", 0), layer["act"][0], layer["act"][1], 0,
                                   *ins, layer["output"], 0, w_at, len(wts), b_at, len(bias),
                                   q_at, len(quant)))
    while (data_off + len(data)) % 4:
        data.append(0)
    body = tensors + b"".join(records) + anchor_bytes + class_bytes + bytes(data)
    total = HEADER_BYTES + len(body) + 4
    h, w, c = g.tensors[inp][:3]
    header = struct.pack("<IHHIHHHHHHIIIII4fffIHHH", MAGIC, VERSION, HEADER_BYTES, total,
                         len(g.tensors), len(g.layers), inp, box, score, len(CLASSES),
                         len(anchors), tensor_off, layer_off, anchor_off, class_off,
                         *VARIANCES, 127.5, 127.5, g.macs, h, w, c)
    header += bytes(HEADER_BYTES - len(header))
    blob = header + body
    return blob + struct.pack("<I", zlib.crc32(blob) & 0xFFFFFFFF)


def write_cpp(path, blob):
    """A const array in a generated .cpp: portable across the host and cross compilers."""
    lines = ["// SPDX-License-Identifier: MIT",
             "// Generated by tools/model/make_random_model.py; do not edit.",
             '#include "vision/DefaultModel.hpp"', "", "namespace vision {", "namespace {",
             f"alignas(16) const unsigned char kBlob[{len(blob)}] = {{"]
    for i in range(0, len(blob), 32):
        lines.append(",".join(str(b) for b in blob[i:i + 32]) + ",")
    lines += ["};", "}  // namespace", "",
              "common::ConstByteSpan defaultModelBlob() noexcept {",
              "    return common::ConstByteSpan(kBlob, sizeof kBlob);", "}", "",
              "}  // namespace vision", ""]
    with open(path, "w") as f:
        f.write("\n".join(lines))


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--blob", required=True)
    p.add_argument("--cpp")
    p.add_argument("--onnx")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--summary", action="store_true")
    a = p.parse_args(argv)
    g, inp, box, score, anchors = build_model(a.seed)
    blob = serialise(g, inp, box, score, anchors)
    with open(a.blob, "wb") as f:
        f.write(blob)
    if a.cpp:
        write_cpp(a.cpp, blob)
    if a.onnx:
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import onnx_export
        with open(a.onnx, "wb") as f:
            f.write(onnx_export.export(g, inp, box, score))
    if a.summary:
        weights = sum(len(l.get("weights", b"")) for l in g.layers)
        print(f"layers {len(g.layers)}, tensors {len(g.tensors)}, anchors {len(anchors)}, "
              f"MACs {g.macs}, weights {weights} B, blob {len(blob)} B")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
