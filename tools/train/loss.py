# SPDX-License-Identifier: MIT
"""SSD matching and the multibox loss with hard-negative mining.

Matching: an anchor is positive for the box it overlaps best when IoU >= 0.45; each box also
takes its best three anchors when they overlap it at all (IoU >= 0.1), because a drone 4 px
wide overlaps even the smallest anchor by little and must not go unmatched. Anchors between
0.3 and the positive threshold are neither positive nor negative. Negatives: the hardest by
loss, three per positive (at least 16 per image, so empty frames teach too).

With shape_min > 0 the extra three must also have the box's shape: centred on each other, anchor
and box overlap by at least shape_min. Without it a 12 x 6 px drone takes an 18 x 12 anchor of the
nearest cell (IoU 0.33), the anchor whose too-large boxes the target window misses such drones
with. Tried at 0.5, it did not stop those boxes and cost the smallest drones their extra
positives, so it is off (docs/detector.md, "Anchors that do not fit the drone")."""
import torch
import torch.nn.functional as F
from torchvision.ops import box_iou, generalized_box_iou_loss

import anchors as anc

POS_IOU, IGNORE_IOU, TOPK, TOPK_MIN_IOU = 0.45, 0.3, 3, 0.1
NEG_PER_POS, MIN_NEG = 3, 16


def yolo_corners(b):
    return torch.stack([b[:, 0] - b[:, 2] / 2, b[:, 1] - b[:, 3] / 2,
                        b[:, 0] + b[:, 2] / 2, b[:, 1] + b[:, 3] / 2], 1)


def shape_iou(a_wh, b_wh):
    """IoU of boxes of widths and heights a_wh and b_wh (..., 2; broadcast) centred on each other."""
    inter = torch.min(a_wh[..., 0], b_wh[..., 0]) * torch.min(a_wh[..., 1], b_wh[..., 1])
    return inter / (a_wh[..., 0] * a_wh[..., 1] + b_wh[..., 0] * b_wh[..., 1] - inter)


def match(gt, anchors, anchor_corners, shape_min=0.0):
    """gt: (G, 5) YOLO boxes with the class id in column 4. Returns labels (A,) long: -1 ignore,
    0 background, class id + 1 (the model's class index) for a positive; and (A, 4) regression
    targets (valid where positive). shape_min: see above; 0 matches as before."""
    a = anchors.shape[0]
    labels = torch.zeros(a, dtype=torch.long)
    targets = torch.zeros(a, 4)
    if gt.shape[0] == 0:
        return labels, targets
    cls = gt[:, 4].long() + 1
    gt = gt[:, :4]
    iou = box_iou(yolo_corners(gt), anchor_corners)          # G x A
    best_iou, best_gt = iou.max(0)
    labels[best_iou >= IGNORE_IOU] = -1
    pos = best_iou >= POS_IOU
    topv, topi = iou.topk(TOPK, dim=1)
    fits = None
    if shape_min > 0.0:  # anchors are (cy, cx, h, w); YOLO boxes (cx, cy, w, h)
        fits = shape_iou(gt[:, None, 2:4], anchors[topi][..., [3, 2]]) >= shape_min
    for g in range(gt.shape[0]):
        for j in range(TOPK):
            if j == 0 or (topv[g, j] >= TOPK_MIN_IOU and (fits is None or bool(fits[g, j]))):
                pos[topi[g, j]] = True
                best_gt[topi[g, j]] = g
    idx = pos.nonzero().squeeze(1)
    labels[idx] = cls[best_gt[idx]]
    targets[idx] = anc.encode(gt[best_gt[idx]], anchors[idx])
    return labels, targets


def multibox(pred_boxes, pred_logits, labels, targets, anchors=None, iou_weight=0.0):
    """Returns (total, box part, class part), each normalised by the number of positives.
    iou_weight > 0 (needs anchors, (A, 4) cy, cx, h, w) adds that many times the GIoU loss of each
    positive's decoded box to the box part. The offsets' smooth L1 weighs a pixel of error on a
    6 px box as it weighs one on a 30 px box, while a match is judged by IoU, where the pixel on
    the small box costs five times more. The predicted box is clamped to the frame first, as the
    engine clamps it (the target lies in the frame already): scored unclamped, the large drones
    the frame edge cuts lost their scores (docs/detector.md, "Boxes trained on their overlap").
    Tried at 1 it halved the near misses at 14-20 m, and took more birds for drones in flight,
    so train.py leaves it at 0."""
    pos = labels > 0
    num_pos = pos.sum().clamp(min=1).float()
    box_loss = F.smooth_l1_loss(pred_boxes[pos], targets[pos], reduction="sum", beta=1.0)
    if iou_weight > 0.0:
        a = anchors.expand(labels.shape + (4,))[pos]
        box_loss = box_loss + iou_weight * generalized_box_iou_loss(
            anc.decode(pred_boxes[pos], a), anc.decode(targets[pos], a, clip=False),
            reduction="sum")
    ce = F.cross_entropy(pred_logits.reshape(-1, pred_logits.shape[-1]),
                         labels.clamp(min=0).reshape(-1), reduction="none").view(labels.shape)
    with torch.no_grad():
        neg_loss = ce.clone()
        neg_loss[labels != 0] = -1.0
        order = neg_loss.argsort(1, descending=True)
        rank = order.argsort(1)
        keep = (NEG_PER_POS * pos.sum(1, keepdim=True)).clamp(min=MIN_NEG)
        neg = (rank < keep) & (labels == 0)
    cls_loss = ce[pos | neg].sum()
    return (box_loss + cls_loss) / num_pos, box_loss / num_pos, cls_loss / num_pos
