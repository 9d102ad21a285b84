#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Embeds a model blob in the firmware as a const array (vision/DefaultModel.hpp's
defaultModelBlob()), after checking its magic and CRC so a damaged file fails the build, not
the flight.  embed_model.py --blob models/kestrel-drone.kmodel --cpp DefaultModel.cpp"""
import argparse
import os
import struct
import sys
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import kmodel  # noqa: E402


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--blob", required=True)
    p.add_argument("--cpp", required=True)
    a = p.parse_args(argv)
    with open(a.blob, "rb") as f:
        blob = f.read()
    if len(blob) < kmodel.HEADER_BYTES + 4 or struct.unpack_from("<I", blob)[0] != kmodel.MAGIC:
        print(f"embed_model: {a.blob} is not a kestrel model blob", file=sys.stderr)
        return 1
    if struct.unpack_from("<I", blob, len(blob) - 4)[0] != zlib.crc32(blob[:-4]) & 0xFFFFFFFF:
        print(f"embed_model: {a.blob} fails its CRC (damaged or truncated)", file=sys.stderr)
        return 1
    kmodel.write_cpp(a.cpp, blob, f"tools/model/embed_model.py from {a.blob}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
