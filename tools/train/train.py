#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Trains the kestrel drone detector (net.Detector) on the simulator's dump and, when present,
drone-real-a; checkpoints as it goes (resume with --resume); at the end calibrates, quantises
and exports the engine's int8 blob, the ONNX twin and the manifest (export.py).

  train.py --synthetic DIR [--real DIR] [--mined DIR] --out DIR [--steps N] [--batch B] [--seed S] [--resume]
           [--init FINAL.pt] [--real-fraction F] [--lr LR] [--export-input HxW]

--mined DIR: frames rendered from flown runs' mistakes (`kestrel-sim --render-frames`, a
train.txt list), trained on as more synthetic frames: they join the synthetic share of each batch.
--init FINAL.pt: fine-tunes a trained model (its weights and anchors) with a fresh optimiser and
schedule, instead of training from scratch; --real-fraction: drone-real-a's share of each batch.
--export-input: the input the exported blob runs at (net.DEPLOY_H x DEPLOY_W); it trains at
net.INPUT_H x INPUT_W.

Reproducible from the seed on the same machine and thread count (CPU kernels are
deterministic here; data order, augmentation and initialisation all come from the seed)."""
import argparse
import hashlib
import io
import json
import math
import os
import platform
import random
import sys
import time

import numpy as np
import torch
from torchvision.ops import nms
from tqdm import tqdm

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import anchors as anc  # noqa: E402
import data  # noqa: E402
import labels  # noqa: E402
import loss as lossmod  # noqa: E402
import metrics  # noqa: E402
import net as netmod  # noqa: E402


def host_facts(threads):
    """What a bit-for-bit retrain needs besides the seed and the data: the same seed, data and
    code gave another model on another machine (README.md, "Reproducibility and time")."""
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next((l.split(":", 1)[1].strip() for l in f if l.startswith("model name")), cpu)
    except OSError:
        pass
    return dict(torch=torch.__version__, numpy=np.__version__, cpu=cpu, threads=threads)


def seed_all(seed):
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)


def load_sources(a, progress, crop_hw=None):
    """The splits at the training size; with crop_hw, also each training source at that size
    (the blob's input), keyed by id() of its training-size twin, for deploy crops."""
    k = len(netmod.CLASSES) - 1
    deploy = {}

    def load(split, tag, train=False):
        small = data.Cached(*split, a.cache, tag, progress=progress, classes=k)
        if train and crop_hw is not None:
            deploy[id(small)] = data.Cached(*split, a.cache, tag, progress=progress, classes=k, hw=crop_hw)
        return small

    syn = {s: load(data.synthetic_split(a.synthetic, s), f"syn-{s}", s == "train") for s in ("train", "val", "test")}
    real = None
    if a.real and os.path.isdir(os.path.join(a.real, "images")):
        real = {s: load(data.real_split(a.real, s), f"real-{s}", s == "train") for s in ("train", "valid", "test")}
    mined = None
    if a.mined:
        mined = load(data.synthetic_split(a.mined, "train"), "mined-train", True)
    return syn, real, mined, deploy


def training_frame(src, i, deploy, fraction, rng, native=0.0):
    """Frame i of src and its objects: with probability native a crop of the frame at its stored
    (the camera's) size, with probability fraction a crop of it at the blob's input size (both
    data.deploy_crop), else the whole frame at the training size. A stored frame smaller than the
    training input has nothing to crop and trains whole."""
    big = deploy.get(id(src))
    if big is None and native <= 0.0:
        return src.pixels[i], src.objects[i]
    draw = rng.random()  # one draw either way, so native 0 draws the batches it always drew
    if draw < native:
        full = data.decode_native(src.paths[i])
        if full.shape[0] >= netmod.INPUT_H and full.shape[1] >= netmod.INPUT_W:
            return data.deploy_crop(full, src.objects[i], rng)
    elif big is not None and draw < native + fraction:
        return data.deploy_crop(big.pixels[i], src.objects[i], rng)
    return src.pixels[i], src.objects[i]


def native_scale(cached):
    """How much larger the stored frames show a box than the training input (2 for the
    simulator's 640x480), from the first frame."""
    from PIL import Image
    w, _ = Image.open(cached.paths[0]).size
    return w / netmod.INPUT_W


def box_sizes_px(cached):
    b = np.concatenate([x for x in cached.boxes if len(x)] or [np.zeros((0, 4), np.float32)])
    return np.stack([b[:, 2] * netmod.INPUT_W, b[:, 3] * netmod.INPUT_H], 1)


def predict(model, pixels, anchors_t, threshold=0.05, batch=32):
    """Float detections per image: (boxes (n, 4) normalised, scores (n,))."""
    model.eval()
    out = []
    with torch.no_grad():
        for i in range(0, len(pixels), batch):
            x = torch.from_numpy(data.to_input(np.asarray(pixels[i:i + batch])))
            x = x.contiguous(memory_format=torch.channels_last)
            tb, tl = model(x)
            boxes = anc.decode(tb, anchors_t)
            probs = torch.softmax(tl, -1)[..., 1]
            for k in range(x.shape[0]):
                keep = probs[k] >= threshold
                b, s = boxes[k][keep], probs[k][keep]
                idx = nms(b, s, 0.45)[:32]
                out.append((b[idx].numpy(), s[idx].numpy()))
    model.train()
    return out


def evaluate_split(model, cached, anchors_t, limit=None):
    n = len(cached) if limit is None else min(limit, len(cached))
    preds = predict(model, cached.pixels[:n], anchors_t)
    gts = [labels.corners(b) for b in cached.boxes[:n]]
    return {"map50": metrics.average_precision(preds, gts, 0.5), "map50_95": metrics.map_coco(preds, gts)}


def load_init(path):
    """A final.pt's weights, anchor shapes and head layout, with the file's sha256 and summary."""
    with open(path, "rb") as f:
        raw = f.read()  # read once: hashed, then loaded from the same bytes
    ck = torch.load(io.BytesIO(raw))
    digest = hashlib.sha256(raw).hexdigest()
    return dict(model=ck["model"], shapes=ck["shapes"], sha256=digest, summary=ck.get("summary"),
                **netmod.layout_of(ck))


def pick_source(syn_train, mined, i):
    """The synthetic share's index i: the dump's frames first, then the mined ones."""
    return (syn_train, i) if i < len(syn_train) else (mined, i - len(syn_train))


def batches(rng, syn_n, real_n, batch, real_fraction=data.REAL_FRACTION):
    """Endless (source, index) lists: a shuffled pass over each source, real ones mixed in."""
    n_real = int(round(batch * real_fraction)) if real_n else 0
    syn_order, real_order = [], []
    while True:
        if len(syn_order) < batch:
            syn_order += list(rng.permutation(syn_n))
        if n_real and len(real_order) < n_real:
            real_order += list(rng.permutation(real_n))
        pick = [("syn", syn_order.pop()) for _ in range(batch - n_real)]
        pick += [("real", real_order.pop()) for _ in range(n_real)]
        yield pick


def lr_at(step, steps, base):
    warm = min(300, steps // 10)
    if step < warm:
        return base * (step + 1) / warm
    return base * 0.5 * (1 + math.cos(math.pi * (step - warm) / max(1, steps - warm)))


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--synthetic", required=True)
    p.add_argument("--real", default="")
    p.add_argument("--mined", default="", help="frames rendered from what flown runs got wrong (train only)")
    p.add_argument("--out", required=True)
    p.add_argument("--cache", default="")
    p.add_argument("--steps", type=int, default=4000)
    p.add_argument("--batch", type=int, default=16)
    p.add_argument("--lr", type=float, default=3e-3)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--checkpoint-every", type=int, default=250)
    p.add_argument("--resume", action="store_true")
    p.add_argument("--no-export", action="store_true")
    p.add_argument("--export-input", default=f"{netmod.DEPLOY_H}x{netmod.DEPLOY_W}",
                   help="height x width the exported blob runs at (default %(default)s; it trains at "
                        f"{netmod.INPUT_H}x{netmod.INPUT_W})")
    p.add_argument("--fine-head", type=int, default=1, help="1: a head on the stride-4 map too")
    p.add_argument("--fine-blocks", type=int, default=netmod.Detector.FINE_BLOCKS,
                   help="inverted-residual blocks at stride 4, ahead of the stride-4 head")
    p.add_argument("--top-down", type=int, default=1,
                   help="1: the stride-8 tap, projected and doubled, added into the stride-4 head's (default)")
    p.add_argument("--init", default="", help="a final.pt to fine-tune instead of starting from scratch")
    p.add_argument("--real-fraction", type=float, default=data.REAL_FRACTION)
    p.add_argument("--deploy-crops", type=float, default=data.DEPLOY_CROP_FRACTION,
                   help="share of training frames cropped from the frame at the export input (default %(default)s)")
    p.add_argument("--native-crops", type=float, default=data.NATIVE_CROP_FRACTION,
                   help="share of training frames cropped from the frame at its own size, as the target "
                        "window shows it (default %(default)s)")
    p.add_argument("--topk-shape", type=float, default=0.0,
                   help="the IoU of shapes an anchor needs to join a box's best three (loss.match; 0: any)")
    p.add_argument("--iou-loss", type=float, default=0.0,
                   help="weight of the GIoU loss of the decoded boxes, added to the offsets' (loss.multibox; 0: none)")
    p.add_argument("--calibration-tail", type=float, default=0.0,
                   help="share of each inner tensor's calibration values left out of its int8 range at "
                        "each end (export.Calibration; default %(default)s: the whole range)")
    a = p.parse_args(argv)
    if not 0.0 <= a.real_fraction < 1.0:
        p.error("--real-fraction must lie in [0, 1)")
    if not 0.0 <= a.deploy_crops <= 1.0:
        p.error("--deploy-crops must lie in [0, 1]")
    if not 0.0 <= a.native_crops <= 1.0 - a.deploy_crops:
        p.error("--native-crops must lie in [0, 1 - deploy-crops]")
    if not 0.0 <= a.topk_shape <= 1.0:
        p.error("--topk-shape must lie in [0, 1]")
    if not 0.0 <= a.iou_loss <= 10.0:
        p.error("--iou-loss must lie in [0, 10]")
    import export
    try:
        export_hw = export.parse_input(a.export_input)
        export.check_tail(a.calibration_tail)  # before the training, not after it
    except ValueError as e:
        p.error(str(e))
    a.cache = a.cache or os.path.join(a.out, "cache")
    os.makedirs(a.out, exist_ok=True)
    torch.set_num_threads(a.threads)
    seed_all(a.seed)

    # Crops need a larger frame than the training input; at the training size there is nothing to crop.
    crop_hw = export_hw if a.deploy_crops > 0 and export_hw[0] > netmod.INPUT_H and export_hw[1] > netmod.INPUT_W \
        else None
    syn, real, mined, deploy = load_sources(a, tqdm, crop_hw)
    init = load_init(a.init) if a.init else None
    if a.fine_blocks < 1:
        p.error("--fine-blocks must be at least 1")
    model = netmod.Detector(**(netmod.layout_of(init) if init else
                               dict(fine_head=bool(a.fine_head), fine_blocks=a.fine_blocks,
                                    top_down=bool(a.top_down))))
    if init:  # its head was trained on its anchors: they stay
        shapes = init["shapes"]
        model.load_state_dict(init["model"])
    else:
        sizes = box_sizes_px(syn["train"])
        if real is not None:
            sizes = np.concatenate([sizes, box_sizes_px(real["train"])])
        if mined is not None:
            sizes = np.concatenate([sizes, box_sizes_px(mined)])
        scaled = []
        if crop_hw is not None:  # the crops show the same boxes at the export input's scale
            scaled.append(sizes * np.array([crop_hw[1] / netmod.INPUT_W, crop_hw[0] / netmod.INPUT_H], np.float32))
        if a.native_crops > 0:  # and the native crops at the stored size, twice the training size's
            scaled.append(sizes * np.float32(native_scale(syn["train"])))
        sizes = np.concatenate([sizes] + scaled)
        shapes = anc.fit_shapes(sizes, seed=a.seed, maps=len(model.box_heads))
    anchors_np = anc.build(model, shapes)
    anchors_t = torch.from_numpy(anchors_np)
    anchor_corners = anc.corners(anchors_t)
    model = model.to(memory_format=torch.channels_last)
    opt = torch.optim.AdamW(model.parameters(), lr=a.lr, weight_decay=1e-4)
    ckpt_path = os.path.join(a.out, "checkpoint.pt")
    rng = np.random.default_rng(a.seed)
    step, history = 0, []
    spent_s, resumed_at = 0.0, []  # training time and resume points of the runs before this one
    if a.resume and os.path.exists(ckpt_path):
        ck = torch.load(ckpt_path)
        model.load_state_dict(ck["model"])
        opt.load_state_dict(ck["opt"])
        step, history = ck["step"], ck["history"]
        spent_s, resumed_at = ck.get("train_seconds", 0.0), ck.get("resumed_at_steps", []) + [step]
        rng.bit_generator.state = ck["rng"]
        torch.set_rng_state(ck["torch_rng"])
        print(f"resumed at step {step}")
    # A resumed run draws its batches from the saved generator state: deterministic, though not
    # the very batches the uninterrupted run would have drawn after that step.
    syn_n = len(syn["train"]) + (len(mined) if mined is not None else 0)
    gen = batches(rng, syn_n, len(real["train"]) if real else 0, a.batch, a.real_fraction)
    bar = tqdm(total=a.steps, initial=step, desc="train", unit="step", dynamic_ncols=True)
    t0 = time.time()
    while step < a.steps:
        pick = next(gen)
        items = [pick_source(syn["train"], mined, i) if s == "syn" else (real["train"], i) for s, i in pick]
        frames = [training_frame(src, i, deploy, a.deploy_crops, rng, a.native_crops) for src, i in items]
        pixels = np.stack([f for f, _ in frames])
        boxes = [b for _, b in frames]
        x, boxes = data.augment(pixels, boxes, rng)
        x = torch.from_numpy(x).contiguous(memory_format=torch.channels_last)
        lab, tgt = zip(*(lossmod.match(torch.from_numpy(b), anchors_t, anchor_corners, a.topk_shape) for b in boxes))
        for g in opt.param_groups:
            g["lr"] = lr_at(step, a.steps, a.lr)
        pb, pl = model(x)
        total, lb, lc = lossmod.multibox(pb, pl, torch.stack(lab), torch.stack(tgt), anchors_t, a.iou_loss)
        opt.zero_grad()
        total.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 10.0)
        opt.step()
        step += 1
        bar.update(1)
        bar.set_postfix(loss=f"{total.item():.3f}", box=f"{lb.item():.3f}", cls=f"{lc.item():.3f}")
        history.append((step, float(total), float(lb), float(lc)))
        if step % a.checkpoint_every == 0 or step == a.steps:
            torch.save(dict(model=model.state_dict(), opt=opt.state_dict(), step=step, history=history,
                            rng=rng.bit_generator.state, torch_rng=torch.get_rng_state(),
                            shapes=shapes, seed=a.seed, **model.layout(),
                            train_seconds=spent_s + time.time() - t0, resumed_at_steps=resumed_at),
                       ckpt_path + ".tmp")
            os.replace(ckpt_path + ".tmp", ckpt_path)
    bar.close()
    elapsed = time.time() - t0
    val = {"synthetic": evaluate_split(model, syn["val"], anchors_t, limit=800)}
    if real is not None:
        val["real"] = evaluate_split(model, real["valid"], anchors_t)
    summary = dict(steps=a.steps, batch=a.batch, seed=a.seed, **model.layout(),
                   lr=a.lr, real_fraction=a.real_fraction if real else 0.0,
                   train_seconds=round(spent_s + elapsed, 1), resumed_at_steps=resumed_at,
                   host=host_facts(a.threads),
                   anchor_shapes_px=shapes, val_float=val,
                   data={"synthetic_train_sha256": syn["train"].digest(),
                         "real_train_sha256": real["train"].digest() if real else None,
                         "synthetic_images": len(syn["train"]), "real_images": len(real["train"]) if real else 0})
    if crop_hw is not None:  # absent without them, as mined frames are
        summary["deploy_crops"] = dict(fraction=a.deploy_crops, input_hw=list(crop_hw))
    if a.native_crops > 0:
        summary["native_crops"] = dict(fraction=a.native_crops)
    if a.topk_shape > 0:  # absent at 0, so the committed model's manifest reads as it did
        summary["topk_shape"] = a.topk_shape
    if a.iou_loss > 0:
        summary["iou_loss"] = a.iou_loss
    if mined is not None:  # absent otherwise, so a model without them has the manifest it had
        summary["data"].update(mined_train_sha256=mined.digest(), mined_images=len(mined))
    if init:  # what it was fine-tuned from, and how that one was made
        summary["init"] = dict(sha256=init["sha256"], summary=init["summary"])
    torch.save(dict(model=model.state_dict(), shapes=shapes, anchors=anchors_np, summary=summary,
                    **model.layout()),
               os.path.join(a.out, "final.pt"))
    with open(os.path.join(a.out, "train_summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    print("val (float):", json.dumps(val))
    if not a.no_export:
        export.export_from(os.path.join(a.out, "final.pt"), syn["train"], a.out,
                           real_cached=real["train"] if real else None, input_hw=export_hw,
                           tail=a.calibration_tail)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
