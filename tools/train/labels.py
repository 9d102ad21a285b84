# SPDX-License-Identifier: MIT
"""YOLO label files (`class cx cy w h`, normalised), the one reader for training (data.py) and
evaluation (tools/eval). NumPy only, so evaluation needs no PyTorch."""
import os

import numpy as np


def label_path(image_path):
    """images/NAME.jpg -> labels/NAME.txt (both datasets lay their files out this way)."""
    folder, name = os.path.split(image_path)
    return os.path.join(os.path.dirname(folder), "labels", name.rsplit(".", 1)[0] + ".txt")


def read_yolo(path):
    """(n, 4) float32 cx, cy, w, h; a missing file is an image without drones. A malformed line
    is an error naming file and line; boxes without area are dropped."""
    boxes = []
    if os.path.exists(path):
        with open(path) as f:
            for n, line in enumerate(f, 1):
                parts = line.split()
                if not parts:
                    continue
                if len(parts) != 5:
                    raise ValueError(f"{path}:{n}: expected 'class cx cy w h', got {line.strip()!r}")
                cx, cy, w, h = (float(v) for v in parts[1:])
                if w > 0 and h > 0:
                    boxes.append((cx, cy, w, h))
    return np.array(boxes, dtype=np.float32).reshape(-1, 4)


def corners(boxes):
    """(n, 4) cx, cy, w, h -> (n, 4) x0, y0, x1, y1."""
    return np.stack([boxes[:, 0] - boxes[:, 2] / 2, boxes[:, 1] - boxes[:, 3] / 2,
                     boxes[:, 0] + boxes[:, 2] / 2, boxes[:, 1] + boxes[:, 3] / 2], 1)
