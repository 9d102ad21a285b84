# SPDX-License-Identifier: MIT
"""The float ONNX twin of a kestrel int8 graph (a kmodel graph): the same layers with
the dequantised weights, for OpenCV DNN (FP32 on the CPU, FP16 on the NCS2).

  weight = w_int8 * real_c * out_scale / in_scale,  bias = bias_int32 * real_c * out_scale
where real_c = multiplier_c / 2^31 * 2^shift_c is the requantisation the engine applies, so the
float layer computes what the int8 layer approximates. Every conv and add ends in the real
range of its int8 clamp ([0, 6] for ReLU6, the int8 saturation otherwise) as a Clip with
min/max attributes: opset 10, which Debian's OpenCV 4.6 importer accepts (it rejects the
three-input Clip of opset 11+). Layout NCHW; input 1x3xHxW float, real = scale * (q - zero);
outputs "boxes" 1xAx4 and "scores" 1xAxclasses in the blob's anchor order (a head's NHWC
flattening: Transpose to NHWC, then Reshape)."""
import math
import struct

import onnx_writer as ow
from kmodel import OP_ADD, OP_CONCAT, OP_CONV, OP_DW, OP_RESHAPE, OP_UPSAMPLE  # the blob's op codes


def _real(mult, shift):
    return mult / float(1 << 31) * math.pow(2.0, shift)


def _same_pads(h, w, k, s):
    pads = []
    for n in (h, w):
        out = (n + s - 1) // s
        total = max(0, (out - 1) * s + k - n)
        pads.append((total // 2, total - total // 2))
    return [pads[0][0], pads[1][0], pads[0][1], pads[1][1]]  # top, left, bottom, right


class _Exporter:
    def __init__(self, g, inp, box, score):
        self.g, self.nodes, self.inits = g, [], []
        self.names = {inp: "input", box: "boxes", score: "scores"}

    def name(self, t):
        return self.names.get(t, "t%d" % t)

    def clip(self, pre, layer):
        _, _, _, scale, zp, _ = self.g.tensors[layer["output"]]
        lo, hi = layer["act"]
        self.nodes.append(ow.node("Clip", [pre], [self.name(layer["output"])], pre + "_clip",
                                  min=float(scale * (lo - zp)), max=float(scale * (hi - zp))))

    def conv(self, i, layer):
        x, y = layer["inputs"][0], layer["output"]
        h, w, in_c, in_scale, _, _ = self.g.tensors[x]
        out_c, out_scale = self.g.tensors[y][2], self.g.tensors[y][3]
        k, dw = layer["kernel"], layer["op"] == OP_DW
        q = layer["quant"]
        real = [_real(q[c], q[out_c + c]) for c in range(out_c)]
        wq = struct.unpack("<%db" % len(layer["weights"]), layer["weights"])
        wf = []
        if dw:  # HWC -> C,1,H,W
            for c in range(out_c):
                f = real[c] * out_scale / in_scale
                wf += [wq[(ky * k + kx) * out_c + c] * f for ky in range(k) for kx in range(k)]
            dims = [out_c, 1, k, k]
        else:  # OHWI -> OIHW
            for o in range(out_c):
                f = real[o] * out_scale / in_scale
                base = o * k * k * in_c
                wf += [wq[base + (ky * k + kx) * in_c + ci] * f
                       for ci in range(in_c) for ky in range(k) for kx in range(k)]
            dims = [out_c, in_c, k, k]
        bf = [layer["bias"][c] * real[c] * out_scale for c in range(out_c)]
        wn, bn, pre = "w%d" % i, "b%d" % i, "conv%d" % i
        self.inits += [ow.tensor(wn, dims, wf), ow.tensor(bn, [out_c], bf)]
        self.nodes.append(ow.node("Conv", [self.name(x), wn, bn], [pre], pre,
                                  kernel_shape=[k, k], strides=[layer["stride"]] * 2,
                                  pads=_same_pads(h, w, k, layer["stride"]), dilations=[1, 1],
                                  group=out_c if dw else 1))
        self.clip(pre, layer)

    def add(self, i, layer):
        a, b = layer["inputs"]
        pre = "add%d" % i
        self.nodes.append(ow.node("Add", [self.name(a), self.name(b)], [pre], pre))
        self.clip(pre, layer)

    def reshape(self, i, layer):
        x, y = layer["inputs"][0], layer["output"]
        rows, cols = self.g.tensors[y][0], self.g.tensors[y][2]
        nhwc, shape = "nhwc%d" % i, "shape%d" % i
        self.inits.append(ow.tensor(shape, [3], [1, rows, cols], ow.INT64))
        self.nodes.append(ow.node("Transpose", [self.name(x)], [nhwc], nhwc, perm=[0, 2, 3, 1]))
        self.nodes.append(ow.node("Reshape", [nhwc, shape], [self.name(y)], "reshape%d" % i))

    def upsample(self, i, layer):
        """Resize (opset 10: scales as the second input) by 2, nearest; a Slice cuts the odd
        map's extra row or column, as the engine's shorter output does."""
        x, y = layer["inputs"][0], layer["output"]
        h, w = self.g.tensors[x][:2]
        oh, ow_ = self.g.tensors[y][:2]
        scales, pre = "scales%d" % i, "up%d" % i
        self.inits.append(ow.tensor(scales, [4], [1.0, 1.0, 2.0, 2.0]))
        out = self.name(y) if (oh, ow_) == (2 * h, 2 * w) else pre
        self.nodes.append(ow.node("Resize", [self.name(x), scales], [out], pre, mode="nearest"))
        if out == pre:
            names = ["starts%d" % i, "ends%d" % i, "axes%d" % i]
            for n, v in zip(names, ([0, 0], [oh, ow_], [2, 3])):
                self.inits.append(ow.tensor(n, [2], v, ow.INT64))
            self.nodes.append(ow.node("Slice", [pre] + names, [self.name(y)], "slice%d" % i))

    def concat(self, i, layer):
        assert layer.get("axis", 0) == 0, "only the heads' row concat is exported"
        self.nodes.append(ow.node("Concat", [self.name(t) for t in layer["inputs"]],
                                  [self.name(layer["output"])], "concat%d" % i, axis=1))

    def run(self):
        ops = {OP_CONV: self.conv, OP_DW: self.conv, OP_ADD: self.add, OP_RESHAPE: self.reshape,
               OP_CONCAT: self.concat, OP_UPSAMPLE: self.upsample}
        for i, layer in enumerate(self.g.layers):
            ops[layer["op"]](i, layer)


def export(g, inp, box, score):
    """Returns the ONNX ModelProto bytes of graph g."""
    e = _Exporter(g, inp, box, score)
    e.run()
    h, w, c = g.tensors[inp][:3]
    outs = [ow.value_info("boxes", [1, g.tensors[box][0], g.tensors[box][2]]),
            ow.value_info("scores", [1, g.tensors[score][0], g.tensors[score][2]])]
    return ow.model("kestrel_ssdlite", e.nodes, e.inits, [ow.value_info("input", [1, c, h, w])],
                    outs)
