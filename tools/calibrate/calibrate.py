#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Fits kestrel's range law to labelled (box, true range) pairs and writes the .params file the
firmware loads (`kestrel --params FILE`).

    tools/calibrate/calibrate.py PAIRS.csv [--params CURRENT.params] [--out kestrel.params]

Two fits, both by default (--fit sizes|paper|both):
  sizes  the corrected profile's class size table, CLS{0,1,2}_W_M and CLS{0,1,2}_H_M: the
         firmware's law, a target of size W at range r subtends 2 atan(W / 2r) between the rays
         through its box's edge midpoints (the pinhole law range = f W / w on the axis), fitted
         by least squares on the subtended size, where the detector's edge noise is (so the fit
         is unbiased by it); boxes within CLIP_MARGIN_PX of the frame edge are rejected, as
         the firmware does.
  paper  Algorithm 1's three-piece depth law on the box area fraction, PAP_A{0,1,2} and
         PAP_B{0,1,2} (z_D = a size + b per piece, breaks PAP_S1 and PAP_S2 kept): ordinary
         least squares on the depth per piece; a piece with fewer than 3 pairs keeps its values.

The CSV (header row, then one pair per row; extra columns are ignored):
  image_w_px,image_h_px  the frame the box was measured in
  x0_px,y0_px,x1_px,y1_px  the box, pixels, x right, y down, x0 < x1, y0 < y1
  class                    the detector class, 0..2 (the row of the size table)
  range_m                  true distance camera to target centre, metres
`kestrel-sim --dump-ranging N --out DIR` writes DIR/ranging.csv from simulator ground truth.

The camera (CAM_WIDTH_PX, CAM_HEIGHT_PX, CAM_HFOV_DEG, CAM_VFOV_DEG, CAM_CX_PX, CAM_CY_PX,
CAM_K1, CAM_K2) and CLIP_MARGIN_PX come from --params when it has them, else the firmware's
defaults (Pi Camera V2, 640 x 480); a frame of another size scales the intrinsics. The output
holds the rows of --params (when given) with the fitted ones replaced. Standard library only.
"""
import argparse
import csv
import math
import os
import statistics
import sys

COLUMNS = ("image_w_px", "image_h_px", "x0_px", "y0_px", "x1_px", "y1_px", "class", "range_m")
CLASS_COUNT = 3
REAL32 = 9  # MAV_PARAM_TYPE_REAL32
COMPONENT = 191
# The firmware's defaults (guidance/Params.hpp), used for what --params does not give.
DEFAULTS = {
    "CAM_WIDTH_PX": 640.0, "CAM_HEIGHT_PX": 480.0, "CAM_HFOV_DEG": 62.2, "CAM_VFOV_DEG": 48.8,
    "CAM_CX_PX": 320.0, "CAM_CY_PX": 240.0, "CAM_K1": 0.0, "CAM_K2": 0.0, "CLIP_MARGIN_PX": 2.0,
    "CLS0_W_M": 0.25, "CLS0_H_M": 0.25, "CLS1_W_M": 0.35, "CLS1_H_M": 0.35,
    "CLS2_W_M": 0.6, "CLS2_H_M": 0.6,
    "PAP_S1": 0.04, "PAP_S2": 0.4, "PAP_A0": -120.0, "PAP_B0": 7.2, "PAP_A1": -3.42,
    "PAP_B1": 2.2, "PAP_A2": -3.25, "PAP_B2": 0.5,
}
MIN_PIECE_PAIRS = 3
OUTLIER_MADS = 5.0  # a pair this many median absolute deviations off the first fit is dropped


class CalibrationError(Exception):
    """A problem with the input, already phrased for the user (file and line)."""


# ---------------------------------------------------------------------------------------------
# Input

def read_params(path):
    """name -> (value, type) from a QGroundControl .params file; comments and other components skipped."""
    rows = {}
    try:
        f = open(path)
    except OSError as e:
        raise CalibrationError("%s: cannot open: %s" % (path, e.strerror))
    with f:
        for n, line in enumerate(f, 1):
            line = line.rstrip("\r\n")
            if not line.strip() or line.startswith("#"):
                continue
            fields = line.split("\t")
            if len(fields) != 5:
                raise CalibrationError("%s:%d: expected 5 tab-separated fields, found %d" % (path, n, len(fields)))
            try:
                comp, value, ptype = int(fields[1]), float(fields[3]), int(fields[4])
            except ValueError:
                raise CalibrationError("%s:%d: bad number in '%s'" % (path, n, line))
            if comp == COMPONENT:
                rows[fields[2]] = (value, ptype)
    return rows


def read_pairs(path):
    """The CSV's rows as dicts of floats (class as int), each with its line number."""
    try:
        f = open(path, newline="")
    except OSError as e:
        raise CalibrationError("%s: cannot open: %s" % (path, e.strerror))
    pairs = []
    with f:
        reader = csv.reader(f)
        header = next(reader, None)
        if header is None:
            raise CalibrationError("%s:1: empty file (want a header: %s)" % (path, ",".join(COLUMNS)))
        header = [h.strip() for h in header]
        missing = [c for c in COLUMNS if c not in header]
        if missing:
            raise CalibrationError("%s:1: header lacks column%s %s (want %s)" % (
                path, "s" if len(missing) > 1 else "", ", ".join(missing), ",".join(COLUMNS)))
        idx = {c: header.index(c) for c in COLUMNS}
        for row in reader:
            n = reader.line_num
            if not row or all(not c.strip() for c in row):
                continue
            if len(row) != len(header):
                raise CalibrationError("%s:%d: %d fields, the header has %d" % (path, n, len(row), len(header)))
            pairs.append(parse_pair(path, n, row, idx))
    if not pairs:
        raise CalibrationError("%s: no pairs after the header" % path)
    return pairs


def parse_pair(path, n, row, idx):
    p = {"line": n}
    for c in COLUMNS:
        text = row[idx[c]].strip()
        try:
            v = float(text)
        except ValueError:
            raise CalibrationError("%s:%d: %s is not a number: '%s'" % (path, n, c, text))
        if not math.isfinite(v):
            raise CalibrationError("%s:%d: %s is not finite: '%s'" % (path, n, c, text))
        p[c] = v
    if p["image_w_px"] <= 0 or p["image_h_px"] <= 0:
        raise CalibrationError("%s:%d: image size must be positive" % (path, n))
    if not p["x1_px"] > p["x0_px"] or not p["y1_px"] > p["y0_px"]:
        raise CalibrationError("%s:%d: empty box (want x0_px < x1_px and y0_px < y1_px)" % (path, n))
    if p["class"] != int(p["class"]) or not 0 <= p["class"] < CLASS_COUNT:
        raise CalibrationError("%s:%d: class must be 0..%d, got '%s'" % (path, n, CLASS_COUNT - 1, row[idx["class"]].strip()))
    p["class"] = int(p["class"])
    if not p["range_m"] > 0:
        raise CalibrationError("%s:%d: range_m must be positive" % (path, n))
    return p


# ---------------------------------------------------------------------------------------------
# Camera: the firmware's CameraModel (guidance/CameraModel.cpp), for the frame of each pair

class Camera:
    def __init__(self, cfg, width_px, height_px):
        sx, sy = width_px / cfg["CAM_WIDTH_PX"], height_px / cfg["CAM_HEIGHT_PX"]
        self.fx = 0.5 * width_px / math.tan(math.radians(0.5 * cfg["CAM_HFOV_DEG"]))
        self.fy = 0.5 * height_px / math.tan(math.radians(0.5 * cfg["CAM_VFOV_DEG"]))
        self.cx, self.cy = cfg["CAM_CX_PX"] * sx, cfg["CAM_CY_PX"] * sy
        self.k1, self.k2 = cfg["CAM_K1"], cfg["CAM_K2"]

    def normalise(self, u, v):
        dx, dy = (u - self.cx) / self.fx, (v - self.cy) / self.fy
        nx, ny = dx, dy
        if self.k1 or self.k2:
            for _ in range(10):  # the firmware's fixed-point inversion of the Brown model
                r2 = nx * nx + ny * ny
                s = 1.0 + self.k1 * r2 + self.k2 * r2 * r2
                nx, ny = dx / s, dy / s
        return nx, ny


def subtended(a, b):
    """2 tan(angle / 2) between two rays (x, y, 1): what a target of size S at range r gives as S / r."""
    ax, ay, bx, by = a[0], a[1], b[0], b[1]
    cx, cy, cz = ay - by, bx - ax, ax * by - ay * bx  # a x b with z = 1 for both
    angle = math.atan2(math.sqrt(cx * cx + cy * cy + cz * cz), ax * bx + ay * by + 1.0)
    return 2.0 * math.tan(0.5 * angle)


def geometry(p, cfg, cams):
    """Subtended width and height of the box (as the firmware measures them), the target's range
    and depth, and whether the box is clipped."""
    key = (p["image_w_px"], p["image_h_px"])
    if key not in cams:
        cams[key] = Camera(cfg, *key)
    cam = cams[key]
    u0, u1, v0, v1 = p["x0_px"], p["x1_px"], p["y0_px"], p["y1_px"]
    uc, vc = 0.5 * (u0 + u1), 0.5 * (v0 + v1)
    a, b = cam.normalise(uc, vc)
    w_n = subtended((cam.normalise(u0, vc)[0], b), (cam.normalise(u1, vc)[0], b))
    h_n = subtended((a, cam.normalise(uc, v0)[1]), (a, cam.normalise(uc, v1)[1]))
    depth = p["range_m"] / math.sqrt(1.0 + a * a + b * b)
    # Scaled like the intrinsics, so the margin means the same on any frame size.
    m = cfg["CLIP_MARGIN_PX"] * p["image_w_px"] / cfg["CAM_WIDTH_PX"]
    clipped = u0 <= m or v0 <= m or u1 >= p["image_w_px"] - m or v1 >= p["image_h_px"] - m
    return w_n, h_n, p["range_m"], depth, clipped


# ---------------------------------------------------------------------------------------------
# Fits

def fit_size(obs):
    """Least squares of s_i = S / r_i (s the subtended size, r the range): S = sum(s/r) / sum(1/r^2).
    Then once more without the pairs OUTLIER_MADS median deviations off (a mislabelled box)."""
    def solve(rows):
        den = sum(1.0 / (d * d) for _, d in rows)
        return sum(s / d for s, d in rows) / den
    size = solve(obs)
    res = [s - size / d for s, d in obs]
    mad = statistics.median(abs(r) for r in res) if res else 0.0
    keep = [o for o, r in zip(obs, res) if mad == 0.0 or abs(r) <= OUTLIER_MADS * 1.4826 * mad]
    if len(keep) >= 2 and len(keep) < len(obs):
        size = solve(keep)
    return size, len(keep), len(obs) - len(keep)


def percentile(values, q):
    v = sorted(values)
    if not v:
        return float("nan")
    return v[min(len(v) - 1, int(round(q / 100.0 * (len(v) - 1))))]


def fit_sizes(pairs, cfg, cams, min_range, max_range, report):
    out = {}
    rejected_clip = rejected_range = 0
    per_class = {c: [] for c in range(CLASS_COUNT)}
    for p in pairs:
        w_n, h_n, rng, _, clipped = geometry(p, cfg, cams)
        if clipped:
            rejected_clip += 1
            continue
        if not min_range <= p["range_m"] <= max_range:
            rejected_range += 1
            continue
        per_class[p["class"]].append((w_n, h_n, rng))
    report.append("size table: %d pairs, %d rejected as clipped by the frame edge, %d outside %.1f-%.1f m" % (
        len(pairs), rejected_clip, rejected_range, min_range, max_range))
    for c in range(CLASS_COUNT):
        rows = per_class[c]
        if len(rows) < 2:
            report.append("  class %d: %d usable pairs, kept W %.4f m, H %.4f m" % (
                c, len(rows), cfg["CLS%d_W_M" % c], cfg["CLS%d_H_M" % c]))
            continue
        w, nw, ow = fit_size([(r[0], r[2]) for r in rows])
        h, nh, oh = fit_size([(r[1], r[2]) for r in rows])
        out["CLS%d_W_M" % c], out["CLS%d_H_M" % c] = w, h
        err = [abs(w / r[0] - r[2]) / r[2] for r in rows]  # width-only range
        report.append("  class %d: W %.4f m (%d pairs, %d outliers), H %.4f m (%d, %d); width range error "
                      "median %.1f %%, p95 %.1f %%" % (c, w, nw, ow, h, nh, oh,
                                                      100 * statistics.median(err), 100 * percentile(err, 95)))
    return out


def fit_paper(pairs, cfg, cams, report):
    s1, s2 = cfg["PAP_S1"], cfg["PAP_S2"]
    pieces = {0: [], 1: [], 2: []}
    for p in pairs:
        _, _, _, depth, clipped = geometry(p, cfg, cams)
        size = (p["x1_px"] - p["x0_px"]) * (p["y1_px"] - p["y0_px"]) / (p["image_w_px"] * p["image_h_px"])
        if clipped or not size < 0.5:  # the paper computes no depth at or above 0.5
            continue
        pieces[0 if size <= s1 else (1 if size <= s2 else 2)].append((size, depth))
    out = {}
    report.append("paper depth law (z_D = a size + b; breaks %.3g, %.3g):" % (s1, s2))
    for k in range(3):
        rows = pieces[k]
        a, b = cfg["PAP_A%d" % k], cfg["PAP_B%d" % k]
        xs = [r[0] for r in rows]
        if len(rows) >= MIN_PIECE_PAIRS and max(xs) > min(xs):
            mx, my = statistics.fmean(xs), statistics.fmean(r[1] for r in rows)
            sxx = sum((x - mx) ** 2 for x in xs)
            a = sum((x - mx) * (y - my) for x, y in rows) / sxx
            b = my - a * mx
            out["PAP_A%d" % k], out["PAP_B%d" % k] = a, b
            res = [abs(a * x + b - y) for x, y in rows]
            report.append("  piece %d: a %.4g, b %.4g (%d pairs; |depth error| median %.2f m, p95 %.2f m)" % (
                k, a, b, len(rows), statistics.median(res), percentile(res, 95)))
        else:
            report.append("  piece %d: %d pairs, kept a %.4g, b %.4g" % (k, len(rows), a, b))
    return out


# ---------------------------------------------------------------------------------------------
# Output: QGroundControl's .params layout (hal/params/ParamFile.cpp)

def format_params(rows, notes):
    lines = ["# Onboard parameters for Vehicle 1", "#", "# Stack: kestrel", "# Vehicle: Onboard computer", "#"]
    lines += ["# " + n for n in notes]
    lines.append("# Vehicle-Id Component-Id Name Value Type")
    for name in sorted(rows):
        value, ptype = rows[name]
        text = ("%.9g" % value) if ptype in (9, 10) else ("%d" % int(round(value)))
        lines.append("1\t%d\t%s\t%s\t%d" % (COMPONENT, name, text, ptype))
    return "\n".join(lines) + "\n"


def write_atomic(path, text):
    folder = os.path.dirname(path) or "."
    os.makedirs(folder, exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def calibrate(a):
    base = read_params(a.params) if a.params else {}
    cfg = dict(DEFAULTS)
    cfg.update({k: v for k, (v, _) in base.items() if k in DEFAULTS})
    pairs = read_pairs(a.pairs)
    cams, report, fitted = {}, [], {}
    if a.fit in ("sizes", "both"):
        fitted.update(fit_sizes(pairs, cfg, cams, a.min_range_m, a.max_range_m, report))
    if a.fit in ("paper", "both"):
        fitted.update(fit_paper(pairs, cfg, cams, report))
    if not fitted:
        raise CalibrationError("%s: nothing could be fitted (no class or piece has enough unclipped pairs)" % a.pairs)
    rows = dict(base)
    for name, value in fitted.items():
        rows[name] = (value, REAL32)
    notes = ["tools/calibrate/calibrate.py from %s (%d pairs): %s" % (os.path.basename(a.pairs), len(pairs),
                                                                     ", ".join(sorted(fitted)))]
    write_atomic(a.out, format_params(rows, notes))
    report.append("wrote %s (%d fitted, %d rows)" % (a.out, len(fitted), len(rows)))
    return report


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("pairs", help="CSV of labelled (box, true range) pairs")
    ap.add_argument("--params", help="the firmware's current .params: camera and margin from it, its rows kept")
    ap.add_argument("--out", default="build/calibrate/kestrel.params", help="the .params file to write")
    ap.add_argument("--fit", choices=("sizes", "paper", "both"), default="both")
    ap.add_argument("--min-range-m", type=float, default=0.0, help="size fit: ignore pairs nearer than this")
    ap.add_argument("--max-range-m", type=float, default=float("inf"), help="size fit: ignore pairs further")
    a = ap.parse_args(argv)
    try:
        for line in calibrate(a):
            print(line)
    except CalibrationError as e:
        print("calibrate: %s" % e, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
