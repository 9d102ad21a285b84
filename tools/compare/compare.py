#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Paper versus corrected guidance on the whole scenario suite, as one Markdown table.

Runs kestrel-sim --suite for both profiles, then every tracking scenario (has_net, no net
release) over N seeds, and writes docs/paper-vs-corrected.md. Standard library only.

    tools/compare/compare.py --sim build/host/kestrel-sim --scenarios sim/scenarios \
        --work build/compare --doc docs/paper-vs-corrected.md --seeds 20
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys

PROFILES = ("paper", "corrected")


def run(cmd):
    # kestrel-sim exits non-zero when a scenario misses its expectations: that is a result.
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True).stdout


def load(path):
    with open(path) as f:
        return json.load(f)


def suite(sim, scenarios, work, profile):
    out = os.path.join(work, "suite-" + profile)
    os.makedirs(out, exist_ok=True)
    table = run([sim, "--suite", scenarios, "--out", out, "--profile", profile, "--no-video"])
    verdict = dict(re.findall(r"^(\S+)\s+(PASS|FAIL)\s", table, re.M))
    results = {}
    for name in sorted(os.listdir(out)):
        m = os.path.join(out, name, "metrics.json")
        if os.path.isfile(m):
            results[name] = load(m)
            results[name]["verdict"] = verdict.get(name, "?")
    return results


def expectations(scenarios):
    """name -> (file, has_net, net_release, expects capture, net attached later), from the YAML."""
    found = {}
    for fn in sorted(os.listdir(scenarios)):
        if not fn.endswith(".yaml"):
            continue
        text = open(os.path.join(scenarios, fn)).read()
        name = re.search(r"^name:\s*(\S+)", text, re.M)
        has_net = re.search(r"^has_net:\s*true", text, re.M) is not None
        release = re.search(r"^net_release_s:", text, re.M) is not None
        capture = re.search(r"^\s+captured:\s*true", text, re.M) is not None
        attach = re.search(r"^net_attach_s:", text, re.M) is not None
        if name:
            found[name.group(1)] = (os.path.join(scenarios, fn), has_net, release, capture, attach)
    return found


def seeds(sim, path, work, profile, n):
    caps, times = 0, []
    name = os.path.splitext(os.path.basename(path))[0]
    for seed in range(1, n + 1):
        out = os.path.join(work, "seeds-" + profile, "%s-%d" % (name, seed))
        run([sim, "--scenario", path, "--out", out, "--profile", profile, "--no-video",
             "--seed", str(seed)])
        m = load(os.path.join(out, "metrics.json"))
        if m.get("captured"):
            caps += 1
            times.append(m["time_to_capture_s"])
    return caps, times


def fmt(v, digits=2):
    if v is None:
        return "–"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, float):
        if v > 1e6:
            return "–"
        return "%.*f" % (digits, v)
    return str(v)


def scenario_table(res, names):
    lines = ["| scenario | verdict p / c | min sep paper (m) | min sep corrected (m) | collided p / c | captured p / c"
             " | time to capture p / c (s) | Offboard entries p / c | range error median p / c (%) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for n in names:
        p, c = res["paper"].get(n, {}), res["corrected"].get(n, {})
        lines.append("| %s | %s / %s | %s | %s | %s / %s | %s / %s | %s / %s | %s / %s | %s / %s |" % (
            n, p.get("verdict", "?"), c.get("verdict", "?"), fmt(p.get("min_separation_m")), fmt(c.get("min_separation_m")),
            fmt(p.get("collided")), fmt(c.get("collided")),
            fmt(p.get("captured")), fmt(c.get("captured")),
            fmt(p.get("time_to_capture_s"), 1), fmt(c.get("time_to_capture_s"), 1),
            fmt(p.get("offboard_entries")), fmt(c.get("offboard_entries")),
            fmt(p.get("range_error_median_pct"), 1), fmt(c.get("range_error_median_pct"), 1)))
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sim", default="build/host/kestrel-sim")
    ap.add_argument("--scenarios", default="sim/scenarios")
    ap.add_argument("--work", default="build/compare")
    ap.add_argument("--doc", default="docs/paper-vs-corrected.md")
    ap.add_argument("--seeds", type=int, default=20)
    a = ap.parse_args()
    if not os.access(a.sim, os.X_OK):
        sys.exit("compare: %s is not built (make build/host/kestrel-sim)" % a.sim)
    exp = expectations(a.scenarios)
    res = {p: suite(a.sim, a.scenarios, a.work, p) for p in PROFILES}
    names = sorted(set(res["paper"]) | set(res["corrected"]))
    # Avoidance only: never a net on board (a capture is, by definition, closer than 1.9 m).
    avoid = [n for n in names if n in exp and not exp[n][1] and not exp[n][4]
             and (res["corrected"].get(n, {}).get("min_separation_m") or 1e9) < 1e6]
    # Tracking runs: a net from the start, never released, a capture expected.
    tracking = [n for n in names if n in exp and exp[n][1] and not exp[n][2] and exp[n][3]]

    lines = ["# Paper versus corrected guidance", "",
             "Produced by `make compare` (tools/compare/compare.py): the scenario suite "
             "(`kestrel-sim --suite %s`) flown once per profile with each scenario's own seed, "
             "then each tracking scenario over seeds 1…%d. The oracle detector (30 Hz, 1 px "
             "jitter, 5 %% misses, 50 ms latency, out to 40 m) is the same for both profiles; "
             "only positioning (Algorithm 1) and the law (Algorithm 2) differ." % (a.scenarios, a.seeds),
             "", "## Whole suite", ""]
    lines += scenario_table(res, names)
    lines += ["", "Separation is the closest approach of any enemy while no net is on board (with a "
              "net, closing in is the point); collided is a separation under 1 m; "
              "range error is the tracker's range against the truth at fresh detections (all "
              "ranges the detector reports, out to 40 m, every aspect: a quad seen diagonally is "
              "up to 1.24 spans wide).", "", "## Summary", ""]
    lines += ["| figure | paper | corrected |", "|---|---|---|"]
    def count(profile, pred):
        return sum(1 for n in names if pred(res[profile].get(n, {})))
    lines.append("| scenarios meeting their expectations | %d / %d | %d / %d |" % (
        count("paper", lambda m: m.get("verdict") == "PASS"), len(names),
        count("corrected", lambda m: m.get("verdict") == "PASS"), len(names)))
    worst = {p: min([res[p][n]["min_separation_m"] for n in avoid if n in res[p]] or [None]) for p in PROFILES}
    lines.append("| smallest separation in the avoidance scenarios (m) | %s | %s |" % (fmt(worst["paper"]), fmt(worst["corrected"])))
    def collisions(profile):
        return sum(1 for n in avoid if res[profile].get(n, {}).get("collided"))
    lines.append("| collisions in the %d avoidance scenarios (closer than 1 m) | %d | %d |" % (
        len(avoid), collisions("paper"), collisions("corrected")))
    lines.append("| captures in the suite | %d | %d |" % (count("paper", lambda m: m.get("captured")),
                                                        count("corrected", lambda m: m.get("captured"))))
    med = {}
    for p in PROFILES:
        v = [res[p][n]["range_error_median_pct"] for n in names
             if res[p].get(n, {}).get("range_error_median_pct") is not None]
        med[p] = statistics.median(v) if v else None
    lines.append("| median of the scenarios' median range error (%%) | %s | %s |" % (fmt(med["paper"], 1), fmt(med["corrected"], 1)))

    lines += ["", "## Tracking over %d seeds" % a.seeds, "",
              "| scenario | captures paper | captures corrected | median time to capture paper (s) | corrected (s) |",
              "|---|---|---|---|---|"]
    tot = {p: [0, 0, []] for p in PROFILES}
    for n in tracking:
        row = [n]
        cells = {}
        for p in PROFILES:
            caps, times = seeds(a.sim, exp[n][0], a.work, p, a.seeds)
            tot[p][0] += caps
            tot[p][1] += a.seeds
            tot[p][2] += times
            cells[p] = (caps, statistics.median(times) if times else None)
        lines.append("| %s | %d / %d | %d / %d | %s | %s |" % (
            n, cells["paper"][0], a.seeds, cells["corrected"][0], a.seeds,
            fmt(cells["paper"][1], 1), fmt(cells["corrected"][1], 1)))
    def rate(p):
        return "%d / %d (%.0f %%)" % (tot[p][0], tot[p][1], 100.0 * tot[p][0] / tot[p][1]) if tot[p][1] else "–"
    lines.append("| all | %s | %s | %s | %s |" % (
        rate("paper"), rate("corrected"),
        fmt(statistics.median(tot["paper"][2]) if tot["paper"][2] else None, 1),
        fmt(statistics.median(tot["corrected"][2]) if tot["corrected"][2] else None, 1)))
    lines += ["", "## Notes", "",
              "- Ranging for unclipped boxes of the class size, 2–20 m, is measured by "
              "`guidance_tests` (`KESTREL_TEST_REPORT=1`, "
              "`Engagement.OracleLikeBoxesRangeWithinFivePercentMedianAndTheFilterBeatsOneFrame`): "
              "oracle-like boxes (1 px per edge, a tilting quad) give single-frame median 4.8 %, "
              "p95 21 %, filtered median 2.8 %, p95 11 %. The suite's range error above also counts "
              "20–40 m and the diagonal aspect after a pass.", ""]
    os.makedirs(os.path.dirname(a.doc) or ".", exist_ok=True)
    with open(a.doc, "w") as f:
        f.write("\n".join(lines))
    print("compare: wrote %s" % a.doc)


if __name__ == "__main__":
    main()
