# SPDX-License-Identifier: MIT
"""A minimal ONNX ModelProto writer in the standard library (protobuf wire format by hand), so
the build needs no onnx package. Only what a feed-forward float graph needs: nodes with int,
float and int-list attributes, float initialisers (raw_data), inputs and outputs with static
shapes. Field numbers are those of onnx.proto (IR version 7, default domain opset 10)."""
import struct

FLOAT, INT64 = 1, 7  # TensorProto.DataType
ATTR_FLOAT, ATTR_INT, ATTR_STRING, ATTR_INTS = 1, 2, 3, 7  # AttributeProto.AttributeType


def _varint(v):
    out = bytearray()
    v &= (1 << 64) - 1  # negative int64 as two's complement, as protobuf does
    while True:
        b = v & 0x7F
        v >>= 7
        if v:
            out.append(b | 0x80)
        else:
            out.append(b)
            return bytes(out)


def _key(field, wire):
    return _varint((field << 3) | wire)


def _int(field, v):
    return _key(field, 0) + _varint(v)


def _bytes(field, b):
    if isinstance(b, str):
        b = b.encode()
    return _key(field, 2) + _varint(len(b)) + b


def _float(field, v):
    return _key(field, 5) + struct.pack("<f", v)


def attribute(name, value):
    """AttributeProto: name=1, f=2, i=3, s=4, ints=8, type=20."""
    if isinstance(value, str):
        return _bytes(1, name) + _bytes(4, value) + _int(20, ATTR_STRING)
    if isinstance(value, float):
        return _bytes(1, name) + _float(2, value) + _int(20, ATTR_FLOAT)
    if isinstance(value, int):
        return _bytes(1, name) + _int(3, value) + _int(20, ATTR_INT)
    return _bytes(1, name) + b"".join(_int(8, v) for v in value) + _int(20, ATTR_INTS)


def node(op_type, inputs, outputs, name, **attrs):
    """NodeProto: input=1, output=2, name=3, op_type=4, attribute=5."""
    body = b"".join(_bytes(1, i) for i in inputs) + b"".join(_bytes(2, o) for o in outputs)
    body += _bytes(3, name) + _bytes(4, op_type)
    body += b"".join(_bytes(5, attribute(k, v)) for k, v in sorted(attrs.items()))
    return body


def tensor(name, dims, values, data_type=FLOAT):
    """TensorProto: dims=1, data_type=2, name=8, raw_data=9 (little-endian)."""
    fmt = "<%d%s" % (len(values), "f" if data_type == FLOAT else "q")
    return (b"".join(_int(1, d) for d in dims) + _int(2, data_type) + _bytes(8, name)
            + _bytes(9, struct.pack(fmt, *values)))


def value_info(name, dims):
    """ValueInfoProto{name=1, type=2: TypeProto{tensor_type=1: {elem_type=1, shape=2:
    TensorShapeProto{dim=1: {dim_value=1}}}}}."""
    shape = b"".join(_bytes(1, _int(1, d)) for d in dims)
    tensor_type = _int(1, FLOAT) + _bytes(2, shape)
    return _bytes(1, name) + _bytes(2, _bytes(1, tensor_type))


def model(graph_name, nodes, initializers, inputs, outputs, opset=10, producer="kestrel"):
    """GraphProto: node=1, name=2, initializer=5, input=11, output=12.
    ModelProto: ir_version=1, producer_name=2, graph=7, opset_import=8{domain=1, version=2}."""
    graph = b"".join(_bytes(1, n) for n in nodes) + _bytes(2, graph_name)
    graph += b"".join(_bytes(5, t) for t in initializers)
    graph += b"".join(_bytes(11, v) for v in inputs) + b"".join(_bytes(12, v) for v in outputs)
    return (_int(1, 7) + _bytes(2, producer) + _bytes(7, graph)
            + _bytes(8, _bytes(1, "") + _int(2, opset)))
