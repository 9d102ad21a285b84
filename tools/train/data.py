# SPDX-License-Identifier: MIT
"""Training data: YOLO-labelled image folders decoded once into a uint8 cache at the model's
input size (so an epoch costs no JPEG decoding), batches with augmentation that suits a
forward camera (mirror left-right, light, contrast, colour and noise; never upside down).

Two sources: the simulator's dump (`kestrel-sim --dump-dataset`, lists train.txt / val.txt /
test.txt) and drone-real-a (`images/<split>_<name>.jpg`, `labels/<same>.txt`, splits train,
valid, test). Boxes are YOLO (cx, cy, w, h) normalised, which survives the resize to 320x240.
"""
import functools
import hashlib
import os
from multiprocessing import Pool

import numpy as np
from PIL import Image

from labels import DRONE, label_path, read_yolo
from net import INPUT_H, INPUT_W

# drone-real-a's share, when it is there, of each training batch and of the calibration frames.
REAL_FRACTION = 0.25
# The share of training frames that are a crop of the frame at the blob's own input size (net.DEPLOY_H x
# DEPLOY_W) instead of the whole frame at the training size: the blob sees every drone 1.4 times
# as large as the whole 320x240 frame shows it, and only crops train it on those pixels.
DEPLOY_CROP_FRACTION = 0.5
# The share that is a crop of the frame as the camera took it, no resize at all: what the
# firmware's target window (firmware/detect/WindowSchedule.cpp) hands the blob at DET_WIN_ZOOM 1,
# twice as large as the whole 320x240 frame shows a drone. Off by default; see train.py.
NATIVE_CROP_FRACTION = 0.0


def synthetic_split(root, split):
    """(image paths, label paths) of one split of a simulator dump."""
    with open(os.path.join(root, f"{split}.txt")) as f:
        images = [os.path.join(root, line.strip()) for line in f if line.strip()]
    labels = [p.replace("/images/", "/labels/").rsplit(".", 1)[0] + ".txt" for p in images]
    return images, labels


def real_split(root, split):
    """drone-real-a: split is train, valid or test."""
    names = sorted(n for n in os.listdir(os.path.join(root, "images")) if n.startswith(split + "_"))
    images = [os.path.join(root, "images", n) for n in names]
    return images, [label_path(p) for p in images]


def _decode(path):
    im = Image.open(path)
    im.draft("RGB", (INPUT_W, INPUT_H))  # JPEG DCT scaling: a box filter, like the 2:1 bilinear
    im = im.convert("RGB")
    if im.size != (INPUT_W, INPUT_H):
        im = im.resize((INPUT_W, INPUT_H), Image.BILINEAR)
    return np.asarray(im, dtype=np.uint8)


def _engine_taps(src, dst):
    """vision/Preprocess.cpp's bilinear taps: per output index the first source index and the
    8-bit weight of the next, half-pixel centres, clamped at both ends."""
    d = np.arange(dst, dtype=np.int64)
    pos = np.maximum(((2 * d + 1) * src * 256) // (2 * dst) - 128, 0)
    base, frac = pos >> 8, pos & 255
    last = base >= src - 1
    base[last], frac[last] = src - 1, 0
    return base, np.minimum(base + 1, src - 1), frac


def decode_as_engine(path, h, w):
    """One picture resized to h x w with the engine's own arithmetic, bit for bit. The cache's
    DCT decode equals it only at 2:1; the input the blob runs at (net.DEPLOY_H x DEPLOY_W, 0.7
    of the camera's) is not, and PIL's bilinear there is a wider antialiasing filter."""
    rgb = np.asarray(Image.open(path).convert("RGB"), dtype=np.int32)
    y0, y1, fy = _engine_taps(rgb.shape[0], h)
    x0, x1, fx = _engine_taps(rgb.shape[1], w)
    fx, fy = fx[None, :, None], fy[:, None, None]
    top = rgb[y0][:, x0] * (256 - fx) + rgb[y0][:, x1] * fx
    bottom = rgb[y1][:, x0] * (256 - fx) + rgb[y1][:, x1] * fx
    return ((top * (256 - fy) + bottom * fy + 32768) >> 16).astype(np.uint8)


def decode_native(path):
    """One picture at the size it was stored, as the camera's window sees it. Decoded when it is
    drawn (about 3 ms for 640x480): a cache at full size would be 12 GB for 20,000 frames."""
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.uint8)


def _crop_start(rng, big, size, centre=None):
    """A crop's first index on one axis, uniform over those whose crop holds centre (pixels)
    when one is given, else over all."""
    lo, hi = 0, big - size
    if centre is not None:
        c = int(np.clip(np.floor(centre), 0, big - 1))
        lo, hi = max(lo, c - size + 1), min(hi, c)
    return int(rng.integers(lo, hi + 1))


def deploy_crop(pixels, objects, rng, h=INPUT_H, w=INPUT_W):
    """A random h x w crop of one frame at the blob's input size and its objects (n, 4 or more:
    YOLO cx, cy, w, h normalised, then any class column) in the crop's own normalised terms,
    clipped to it; an object whose centre falls outside the crop is dropped. A frame with objects
    is cropped around one of them, drawn at random: a crop anywhere would leave the drone out of
    half of them and train those as empty sky."""
    big_h, big_w = pixels.shape[:2]
    pick = objects[int(rng.integers(len(objects)))] if len(objects) else None
    y0 = _crop_start(rng, big_h, h, None if pick is None else pick[1] * big_h)
    x0 = _crop_start(rng, big_w, w, None if pick is None else pick[0] * big_w)
    out = objects.copy()
    if len(out):
        cx, cy = out[:, 0] * big_w - x0, out[:, 1] * big_h - y0
        half_w, half_h = out[:, 2] * big_w / 2, out[:, 3] * big_h / 2
        keep = (cx >= 0) & (cx < w) & (cy >= 0) & (cy < h)
        left, right = np.clip(cx - half_w, 0, w), np.clip(cx + half_w, 0, w)
        top, bottom = np.clip(cy - half_h, 0, h), np.clip(cy + half_h, 0, h)
        out[:, 0], out[:, 1] = (left + right) / (2 * w), (top + bottom) / (2 * h)
        out[:, 2], out[:, 3] = (right - left) / w, (bottom - top) / h
        out = out[keep & (out[:, 2] > 0) & (out[:, 3] > 0)]
    return pixels[y0:y0 + h, x0:x0 + w], out


class Cached:
    """Images of one split as an N x H x W x 3 uint8 memmap plus per-image box arrays."""

    def __init__(self, images, labels, cache_dir, tag, workers=2, progress=None, classes=1,
                 hw=(INPUT_H, INPUT_W)):
        """classes: how many object classes the model has (YOLO ids 0 .. classes-1); objects of
        other classes are kept out of the training targets, so they train as background.
        hw: the cached size; the training size decodes through the JPEG's own 2:1 scaling, any
        other with the engine's resize (decode_as_engine), as the blob sees the frame."""
        cache_h, cache_w = hw
        self.paths = images
        every = [read_yolo(p, with_class=True) for p in labels]  # (n, 5): cx, cy, w, h, class
        self.objects = [o[o[:, 4] < classes] for o in every]     # the training targets
        self.boxes = [o[o[:, 4] == DRONE, :4] for o in every]    # drones: what is scored
        # The same names can hold other pictures (a mined list rendered again into the same
        # folder), so each file's size and time of writing are part of the key too.
        stamp = []
        for p in images:
            st = os.stat(p)  # once per file: the 20,000-frame dump is stat'ed on every start
            stamp.append("%s %d %d" % (p, st.st_size, st.st_mtime_ns))
        key = hashlib.sha256("\n".join(stamp).encode()).hexdigest()[:16]
        os.makedirs(cache_dir, exist_ok=True)
        path = os.path.join(cache_dir, f"{tag}-{key}-{cache_h}x{cache_w}.u8")
        shape = (len(images), cache_h, cache_w, 3)
        decode = _decode if (cache_h, cache_w) == (INPUT_H, INPUT_W) else \
            functools.partial(decode_as_engine, h=cache_h, w=cache_w)
        if not os.path.exists(path):
            tmp = path + ".part"
            mm = np.memmap(tmp, dtype=np.uint8, mode="w+", shape=shape)
            with Pool(workers) as pool:
                it = pool.imap(decode, images, chunksize=32)
                if progress is not None:
                    it = progress(it, total=len(images), desc=f"cache {tag}", unit="img")
                for i, arr in enumerate(it):
                    mm[i] = arr
            mm.flush()
            del mm
            os.replace(tmp, path)
        self.pixels = np.memmap(path, dtype=np.uint8, mode="r", shape=shape)

    def __len__(self):
        return len(self.paths)

    def digest(self):
        """sha256 over the image and label files' names and sizes (cheap, order-stable)."""
        h = hashlib.sha256()
        for p, o in zip(self.paths, self.objects):  # the targets trained on
            h.update(os.path.basename(p).encode())
            h.update(str(os.path.getsize(p)).encode())
            h.update(np.ascontiguousarray(o[:, :4]).tobytes())
            if (o[:, 4] != DRONE).any():  # drones alone hash as they did before classes were read
                h.update(o[:, 4].tobytes())
        return h.hexdigest()


def augment(pixels, boxes, rng):
    """pixels: B x H x W x 3 uint8 -> float32 B x 3 x H x W in the model's real input range;
    boxes: list of (n, 4 or more) YOLO arrays (cx first), mirrored with the image."""
    x = pixels.astype(np.float32)
    out_boxes = []
    for i in range(x.shape[0]):
        b = boxes[i].copy()
        if rng.random() < 0.5:
            x[i] = x[i, :, ::-1]
            if len(b):
                b[:, 0] = 1.0 - b[:, 0]
        gain = rng.uniform(0.6, 1.4)                    # exposure
        mean = x[i].mean()
        contrast = rng.uniform(0.7, 1.3)
        colour = rng.uniform(0.9, 1.1, size=3).astype(np.float32)
        x[i] = ((x[i] - mean) * contrast + mean) * gain * colour
        if rng.random() < 0.3:
            x[i] += rng.normal(0.0, rng.uniform(2, 8), size=x[i].shape).astype(np.float32)
        out_boxes.append(b)
    np.clip(x, 0, 255, out=x)
    x = (x - 127.5) / 127.5
    return np.ascontiguousarray(x.transpose(0, 3, 1, 2)), out_boxes


def to_input(pixels):
    """No augmentation: uint8 B x H x W x 3 -> float32 B x 3 x H x W."""
    x = (pixels.astype(np.float32) - 127.5) / 127.5
    return np.ascontiguousarray(x.transpose(0, 3, 1, 2))
