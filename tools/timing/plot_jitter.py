#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Draws the executive's start-jitter histograms (one panel per task) from the CSV that
`kestrel --timing-report FILE` writes beside FILE.   plot_jitter.py CSV PNG"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(csv_path, png_path):
    bins = defaultdict(list)
    with open(csv_path, newline="") as f:
        for row in csv.DictReader(f):
            bins[row["task"]].append((int(row["bin_start_us"]), int(row["count"])))
    if not bins:
        print(f"plot_jitter: {csv_path} has no samples", file=sys.stderr)
        return 1
    tasks = list(bins)
    fig, axes = plt.subplots(len(tasks), 1, figsize=(8, 1.9 * len(tasks)), sharex=True, squeeze=False)
    for ax, task in zip(axes[:, 0], tasks):
        xs, counts = zip(*sorted(bins[task]))
        ax.bar(xs, counts, width=9, align="edge", color="#2c7fb8")
        ax.set_yscale("log")
        ax.set_ylabel("runs")
        ax.set_title(f"{task}: start time after the frame's deadline", fontsize=9, loc="left")
    axes[-1, 0].set_xlabel("start jitter (µs, 10 µs bins)")
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)
    print(f"plot_jitter: wrote {png_path}")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
