# SPDX-License-Identifier: MIT
"""YOLO label files (`class cx cy w h`, normalised), the one reader for training (data.py) and
evaluation (tools/eval). NumPy only, so evaluation needs no PyTorch."""
import os

import numpy as np


def label_path(image_path):
    """images/NAME.jpg -> labels/NAME.txt (both datasets lay their files out this way)."""
    folder, name = os.path.split(image_path)
    return os.path.join(os.path.dirname(folder), "labels", name.rsplit(".", 1)[0] + ".txt")


DRONE, BIRD = 0, 1  # YOLO class ids of the simulator's dump (drone-real-a has drones only)


def read_yolo(path, with_class=False):
    """Drones as (n, 4) float32 cx, cy, w, h, or with_class: every box as (n, 5) with the class id
    in column 4. A missing file is an image without objects. A malformed line is an error naming
    file and line; boxes without area are dropped."""
    boxes = []
    if os.path.exists(path):
        with open(path) as f:
            for n, line in enumerate(f, 1):
                parts = line.split()
                if not parts:
                    continue
                if len(parts) != 5:
                    raise ValueError(f"{path}:{n}: expected 'class cx cy w h', got {line.strip()!r}")
                cls = int(parts[0])
                cx, cy, w, h = (float(v) for v in parts[1:])
                if w > 0 and h > 0 and (with_class or cls == DRONE):
                    boxes.append((cx, cy, w, h, cls) if with_class else (cx, cy, w, h))
    return np.array(boxes, dtype=np.float32).reshape(-1, 5 if with_class else 4)


def corners(boxes):
    """(n, 4) cx, cy, w, h -> (n, 4) x0, y0, x1, y1."""
    return np.stack([boxes[:, 0] - boxes[:, 2] / 2, boxes[:, 1] - boxes[:, 3] / 2,
                     boxes[:, 0] + boxes[:, 2] / 2, boxes[:, 1] + boxes[:, 3] / 2], 1)
