# SPDX-License-Identifier: MIT
"""The detector as PyTorch modules that map one to one onto the engine's layers (conv, depthwise,
add; the heads' reshape and concat): every convolution pads the TensorFlow SAME way (the extra
row and column after), so the float network and the int8 blob see the same pixels.

While a `Recorder` is active, a forward pass also writes down the graph in execution order with
each tensor's float values, which is what the exporter folds, calibrates and quantises.
"""
import torch
import torch.nn as nn
import torch.nn.functional as F

# What it trains on: half the camera's 640x480, so a JPEG decodes straight to it (data.py) and
# a step stays inside make model's hour.
INPUT_H, INPUT_W = 240, 320
# What the exported blob runs on. The network is convolutional, so the same weights run on 0.7
# of the camera's pixels, where a distant drone shows 1.4 times as wide as in training. With the
# weights of a 320x240 run that raised whole-frame recall over 1-20 m from 0.863 to 0.928 and
# drone-real-a's test mAP@0.5 from 0.753 to 0.917, for 195 MMAC against 99.7
# (docs/detector.md, "Input size").
DEPLOY_H, DEPLOY_W = 336, 448
# Three anchor shapes per cell on every map; the trainer fits their sizes to the box statistics.
ANCHORS_PER_CELL = 3
# Model class index = YOLO class id + 1; labelled objects of a class not listed (the dump's
# birds, YOLO 1) train as background. A ("bird", 0.8, 0.2) entry teaches birds as a class (the
# firmware drops bird boxes), but at 320x240 a distant drone and a distant bird are the same
# few pixels: trained so, with 1-3 birds put in view of every bird frame, the model called
# 40-64 % of the drones at 15-35 m birds, and its whole-frame recall over 1-20 m fell from
# 0.891 to 0.690 (docs/detector.md, "A bird class").
CLASSES = [("background", 0.0, 0.0), ("drone", 0.35, 0.35)]


class Recorder:
    """Collects the graph of one forward pass: nodes in execution order, tensor ids, values."""

    active = None

    def __init__(self):
        self.nodes = []   # dicts: kind, module, inputs (ids), output (id)
        self.values = []  # torch tensors (N, C, H, W), float
        self.input_id = None
        self.heads = []   # (box tensor id, score tensor id) per map

    def tensor(self, value):
        self.values.append(value.detach())
        return len(self.values) - 1

    def __enter__(self):
        Recorder.active = self
        return self

    def __exit__(self, *exc):
        Recorder.active = None


def same_pad(x, k, stride):
    h, w = x.shape[-2:]
    pads = []
    for n in (w, h):
        out = (n + stride - 1) // stride
        total = max(0, (out - 1) * stride + k - n)
        pads += [total // 2, total - total // 2]
    return F.pad(x, pads) if any(pads) else x


class Conv(nn.Module):
    """Conv or depthwise conv, batch norm (folded at export), ReLU6 or linear."""

    def __init__(self, cin, cout, k=1, stride=1, depthwise=False, relu6=True, bn=True):
        super().__init__()
        if depthwise:
            cout = cin
        self.k, self.stride, self.depthwise, self.relu6 = k, stride, depthwise, relu6
        # At stride 1 an odd kernel's SAME padding is symmetric, so the convolution pads itself
        # (one pass over the tensor instead of two); at stride 2 it may be one-sided (same_pad).
        self.pad_inside = stride == 1 and k % 2 == 1
        self.conv = nn.Conv2d(cin, cout, k, stride, padding=(k - 1) // 2 if self.pad_inside else 0,
                              groups=cin if depthwise else 1, bias=not bn)
        self.bn = nn.BatchNorm2d(cout) if bn else None

    def forward(self, v):
        x, tid = v
        y = self.conv(x if self.pad_inside else same_pad(x, self.k, self.stride))
        if self.bn is not None:
            y = self.bn(y)
        if self.relu6:
            y = F.relu6(y)  # hardtanh: a fused backward, a third of a step faster than clamp's
        rec = Recorder.active
        if rec is None:
            return y, None
        out = rec.tensor(y)
        rec.nodes.append(dict(kind="conv", module=self, inputs=[tid], output=out))
        return y, out


def upsample2(v, hw):
    """Nearest-neighbour, twice the rows and columns, cut to hw: an odd map at one stride has
    one row or column fewer than twice the map at the next (the top-down path into the
    stride-4 head)."""
    x, tid = v
    y = F.interpolate(x, scale_factor=2, mode="nearest")[..., :hw[0], :hw[1]]
    rec = Recorder.active
    if rec is None:
        return y, None
    out = rec.tensor(y)
    rec.nodes.append(dict(kind="upsample2", inputs=[tid], output=out))
    return y, out


def add(a, b):
    y = a[0] + b[0]
    rec = Recorder.active
    if rec is None:
        return y, None
    out = rec.tensor(y)
    rec.nodes.append(dict(kind="add", inputs=[a[1], b[1]], output=out))
    return y, out


class InvertedResidual(nn.Module):
    def __init__(self, cin, cout, expand, stride):
        super().__init__()
        mid = cin * expand
        self.expand = Conv(cin, mid) if expand != 1 else None
        self.dw = Conv(mid, mid, 3, stride, depthwise=True)
        self.project = Conv(mid, cout, relu6=False)
        self.residual = stride == 1 and cin == cout

    def forward(self, v, tap=False):
        """tap=True also returns the expansion (SSD-Lite feeds a head from it)."""
        e = self.expand(v) if self.expand is not None else v
        y = self.project(self.dw(e))
        if self.residual:
            y = add(v, y)
        return (y, e) if tap else y


class Head(nn.Module):
    def __init__(self, cin, width):
        super().__init__()
        self.dw = Conv(cin, cin, 3, depthwise=True)
        self.pw = Conv(cin, ANCHORS_PER_CELL * width, relu6=False, bn=False)

    def forward(self, v):
        return self.pw(self.dw(v))


class Detector(nn.Module):
    """SSD-Lite on a MobileNetV2-style backbone sized for the Pi 3B+ (about 90 MMAC at
    240x320). A 0.35 m drone at 20 m spans about 5 input pixels, so the heads start fine: on the
    stride-4 map too when fine_head (60x80; six maps), else on stride 8 (30x40, 15x20, 8x10,
    4x5, 2x3)."""

    # (expansion, out channels, repeats, stride); the second stage is the stride-4 one, and its
    # repeats are fine_blocks: the depth (and context) the stride-4 head's features get.
    STAGES = [(1, 8, 1, 1), (4, 16, 2, 2), (4, 24, 3, 2), (4, 48, 3, 2), (4, 64, 2, 2)]
    FINE_BLOCKS = 2

    def __init__(self, classes=len(CLASSES), fine_head=False, fine_blocks=FINE_BLOCKS, top_down=False):
        super().__init__()
        self.num_classes = classes
        self.top_down = top_down and fine_head
        self.fine_head = fine_head
        self.fine_blocks = fine_blocks
        stages = list(self.STAGES)
        stages[1] = stages[1][:2] + (fine_blocks,) + stages[1][3:]
        # A head taps the expansion of the first stride-2 block out of each of these strides
        # (the input's stride there, whatever the input size).
        self.tap_strides = (4, 8, 16) if fine_head else (8, 16)
        self.stem = Conv(3, 16, 3, 2)
        blocks, cin = [], 16
        for t, c, n, s in stages:
            for i in range(n):
                blocks.append(InvertedResidual(cin, c, t, s if i == 0 else 1))
                cin = c
        self.blocks = nn.ModuleList(blocks)
        self.last = Conv(cin, 256)
        self.extras = nn.ModuleList([
            nn.ModuleList([Conv(256, 64), Conv(64, 64, 3, 2, depthwise=True), Conv(64, 128)]),
            nn.ModuleList([Conv(128, 32), Conv(32, 32, 3, 2, depthwise=True), Conv(32, 64)]),
        ])
        # taps: [fine_head: the expansion of the first stride-2 block into 30x40 (64 ch at
        # 60x80)], the expansion of the first stride-2 block into 15x20 (96 ch at 30x40), that
        # of the first into 8x10 (192 ch at 15x20), last (256), extras (128, 64)
        tap_channels = ([16 * 4] if fine_head else []) + [24 * 4, 48 * 4, 256, 128, 64]
        # top_down: the stride-8 tap (96 ch), projected to the stride-4 tap's 64 channels and
        # doubled, is added to that tap: the stride-4 head sees the deeper stage's context.
        self.lateral = Conv(24 * 4, 16 * 4) if self.top_down else None
        self.box_heads = nn.ModuleList([Head(c, 4) for c in tap_channels])
        self.score_heads = nn.ModuleList([Head(c, classes) for c in tap_channels])

    def layout(self):
        """The constructor arguments that rebuild this network: saved beside its weights."""
        return dict(fine_head=self.fine_head, fine_blocks=self.fine_blocks, top_down=self.top_down)

    def feature_maps(self, v):
        v = self.stem(v)
        stride = self.stem.stride
        taps = []
        for b in self.blocks:
            if b.dw.stride == 2 and stride in self.tap_strides and b.expand is not None:
                v, e = b(v, tap=True)
                taps.append(e)
            else:
                v = b(v)
            stride *= b.dw.stride
        v = self.last(v)
        taps.append(v)
        for ex in self.extras:
            for layer in ex:
                v = layer(v)
            taps.append(v)
        if self.top_down:
            taps[0] = add(taps[0], upsample2(self.lateral(taps[1]), taps[0][0].shape[-2:]))
        return taps

    def forward(self, x):
        """x: N x 3 x H x W real input ((pixel - 127.5) / 127.5). Returns boxes N x A x 4
        (cy, cx, h, w offsets) and logits N x A x classes, in the blob's anchor order."""
        rec = Recorder.active
        tid = rec.tensor(x) if rec is not None else None
        if rec is not None:
            rec.input_id = tid
        taps = self.feature_maps((x, tid))
        boxes, scores = [], []
        for tap, bh, sh in zip(taps, self.box_heads, self.score_heads):
            b, s = bh(tap), sh(tap)
            if rec is not None:
                rec.heads.append((b[1], s[1]))
            n = x.shape[0]
            boxes.append(b[0].permute(0, 2, 3, 1).reshape(n, -1, 4))
            scores.append(s[0].permute(0, 2, 3, 1).reshape(n, -1, self.num_classes))
        return torch.cat(boxes, 1), torch.cat(scores, 1)


def layout_of(saved):
    """Detector arguments from a saved checkpoint, final.pt or load_init dict. A file from before
    a field was recorded gets what its network had: no stride-4 head, two blocks at stride 4."""
    return dict(fine_head=bool(saved.get("fine_head", False)),
                fine_blocks=saved.get("fine_blocks", Detector.FINE_BLOCKS),
                top_down=bool(saved.get("top_down", False)))
