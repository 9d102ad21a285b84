#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Flies scenarios with the real detector over many seeds, for one or more models and parameter
files, as one table.

A model is only worth shipping if the loop flies at least as well on it, and one seed says
little: this runs `kestrel-sim --detector vision` for every model x scenario x seed (in
parallel), reads each run's metrics.json and prints, per model and scenario, the figures
docs/detector.md quotes: the smallest and median separation and the seeds under 3 m (counted
while no net is on board, so a run that releases its net has both), captures and the median
time to capture (a net on board), the runs that entered Offboard more than once, and the
median count of frames with a box on nothing. Standard library only.

With --mine FILE it also joins every run's false_alarms.txt and missed.txt (the recipes of the
frames where the detector put a box on nothing, and of those where it found no box on a drone
it looked at) into FILE, for `kestrel-sim --render-frames` to render as training data. Mine on
seeds the tables are not flown on (--first-seed), so that a model trained on them is still
scored on runs it has not seen.

With --params FILE (a QGroundControl .params file, as `kestrel --params` loads it) the firmware
flies with those parameters; repeat it to compare several, and name `defaults` for the
firmware's own. Every model flies with every parameter file. A file the firmware does not
take whole (a line it refuses keeps its default) stops the study before it flies.

    tools/eval/flight.py --params defaults --params tuned.params \
        --scenario sim/scenarios/enemy_below.yaml --seeds 20 --jobs 2
    tools/eval/flight.py --model embedded --model build/model/kestrel-drone.kmodel \
        --scenario sim/scenarios/headon_12mps.yaml --scenario sim/scenarios/track_slow.yaml \
        --seeds 20 --jobs 2
    tools/eval/flight.py --scenario sim/scenarios/overtaking.yaml --first-seed 101 --seeds 10 \
        --mine build/data/mined.txt
"""
import argparse
import concurrent.futures
import json
import os
import statistics
import subprocess
import sys

EMBEDDED = "embedded"  # the model compiled into kestrel-sim (models/kestrel-drone.kmodel)
DEFAULTS = "defaults"  # the firmware's own parameters (no --params)
MIN_SAFE_SEPARATION_M = 3.0
MINED_FILES = ("false_alarms.txt", "missed.txt")  # kestrel-sim's frame recipes of a vision run


def command(sim, scenario, model, params, seed, out):
    """The kestrel-sim command line of one run."""
    cmd = [sim, "--scenario", scenario, "--out", out, "--detector", "vision", "--no-video",
           "--seed", str(seed)]
    if model != EMBEDDED:
        cmd += ["--model", model]
    if params != DEFAULTS:
        cmd += ["--params", params]
    return cmd


def variant_name(model_name, params):
    """A table row's name: the model's, and the parameter file's when one is given."""
    return model_name if params == DEFAULTS else "%s + %s" % (model_name, os.path.basename(params))


def run_sim(cmd, out):
    """Runs one kestrel-sim command that writes into out -> (its metrics.json, or None when it
    wrote none; its stderr lines). kestrel-sim exits non-zero when a scenario misses its
    expectations: a result. It makes out and the folders above it itself."""
    for stale in ("metrics.json", "boxes.csv") + MINED_FILES:  # an earlier run's: not this one's result
        if os.path.isfile(os.path.join(out, stale)):
            os.remove(os.path.join(out, stale))
    said = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True).stderr
    told = [line for line in said.splitlines() if line.strip()]
    path = os.path.join(out, "metrics.json")
    if not os.path.isfile(path):
        return None, told
    with open(path) as f:
        return json.load(f), told


def fly(sim, scenario, model, params, seed, out):
    """One run's metrics; None when it crashed or refused its input (summarise() counts it)."""
    return run_sim(command(sim, scenario, model, params, seed, out), out)[0]


def check_params(sim, scenario, params, out):
    """Flies `scenario` once with the oracle to see that the firmware took every line of
    `params`. It refuses a line it cannot take (a misspelt name, a value out of range) and
    flies that parameter at its default, so a study would otherwise show the defaults' figures
    under the file's name. None when every line was taken, else why not."""
    cmd = [sim, "--scenario", scenario, "--out", out, "--detector", "oracle", "--no-video",
           "--params", params]
    m, told = run_sim(cmd, out)
    if m is None:
        return "the simulator did not fly with it%s" % (": " + told[-1] if told else "")
    if m.get("params_refused", 0) > 0:
        return "the firmware refused %d of its lines:\n%s" % (
            m["params_refused"], "\n".join(line for line in told if "params:" in line))
    return None


def summarise(runs):
    """runs: [(seed, metrics or None)] of one model and scenario -> the table's figures."""
    done = [(s, m) for s, m in runs if m is not None]
    s = {"runs": len(runs), "failed_runs": sorted(seed for seed, m in runs if m is None)}
    s["repeat_entries"] = sorted(seed for seed, m in done if m["offboard_entries"] > 1)
    # Where there is nothing to avoid (birds_only), any takeover is a false one: how many runs
    # were taken over, on how many entries, and for how long over all the runs.
    s["runs_taken_over"] = sum(1 for _, m in done if m["offboard_entries"] > 0)
    s["offboard_entries"] = sum(m["offboard_entries"] for _, m in done)
    s["time_in_offboard_s"] = sum(m["time_in_offboard_s"] for _, m in done)
    false_frames = [m["vision"]["frames_false_alarm"] for _, m in done if "vision" in m]
    s["false_alarm_frames_median"] = statistics.median(false_frames) if false_frames else None
    s["has_net"] = any(m["has_net"] for _, m in done)
    if s["has_net"]:
        times = [m["time_to_capture_s"] for _, m in done if m["captured"]]
        s["captures"] = len(times)
        s["capture_time_median_s"] = statistics.median(times) if times else None
    # Separation counts only while no net is on board (kestrel-sim's metrics), so a run that
    # releases its net has one too: both are shown.
    seps = [(m["min_separation_m"], seed) for seed, m in done if m["min_separation_m"] is not None]
    s["min_separation_m"] = min(seps)[0] if seps else None
    s["median_separation_m"] = statistics.median(v for v, _ in seps) if seps else None
    s["seeds_under_3m"] = sorted(seed for v, seed in seps if v < MIN_SAFE_SEPARATION_M) if seps else None
    return s


def mined_lines(out):
    """The recipe lines of one run's false_alarms.txt and missed.txt (none when it wrote none)."""
    lines = []
    for name in MINED_FILES:
        path = os.path.join(out, name)
        if os.path.isfile(path):
            with open(path) as f:
                lines += [line.rstrip("\n") for line in f if line.strip() and not line.startswith("#")]
    return lines


def fmt(v, digits=2):
    if v is None:
        return "–"
    if isinstance(v, list):
        return "%d%s" % (len(v), " (%s)" % ", ".join(map(str, v)) if v else "")
    if isinstance(v, float):
        return "%.*f" % (digits, v)
    return str(v)


def table(results):
    """results: {(model, scenario): summary} -> Markdown lines."""
    lines = ["| model | scenario | smallest / median separation (m) | seeds under 3 m | captures "
             "| median time to capture (s) | runs with > 1 Offboard entry "
             "| runs taken over (entries); time in Offboard, all runs (s) | median frames with a box on nothing "
             "| failed runs |", "|---|---|---|---|---|---|---|---|---|---|"]
    for (model, scenario), s in results.items():
        sep, under, caps, ttc = "–", "–", "–", "–"
        if s["min_separation_m"] is not None:
            sep = "%s / %s" % (fmt(s["min_separation_m"]), fmt(s["median_separation_m"]))
            under = fmt(s["seeds_under_3m"])
        if s["has_net"]:
            caps, ttc = "%d / %d" % (s["captures"], s["runs"]), fmt(s["capture_time_median_s"], 1)
        taken = "%d (%d); %.1f" % (s["runs_taken_over"], s["offboard_entries"], s["time_in_offboard_s"])
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            model, scenario, sep, under, caps, ttc, fmt(s["repeat_entries"]), taken,
            fmt(s["false_alarm_frames_median"], 1), fmt(s["failed_runs"])))
    return lines


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sim", default="build/host/kestrel-sim")
    ap.add_argument("--model", action="append", help="a .kmodel, or 'embedded' (default)")
    ap.add_argument("--params", action="append",
                    help="a QGroundControl .params file the firmware loads, or 'defaults' (default)")
    ap.add_argument("--scenario", action="extend", nargs="+", required=True,
                    help="scenario files; repeat it or name several at once")
    ap.add_argument("--seeds", type=int, default=20, help="how many seeds")
    ap.add_argument("--first-seed", type=int, default=1, help="the seeds flown: this one and the next")
    ap.add_argument("--mine", help="join the runs' frames the detector got wrong into this recipe list")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--work", default="build/flight")
    ap.add_argument("--json", help="also write every summary here")
    a = ap.parse_args(argv)
    models = a.model or [EMBEDDED]
    param_files = a.params or [DEFAULTS]
    if not os.access(a.sim, os.X_OK):
        sys.exit("flight: %s is not built (make build/host/kestrel-sim)" % a.sim)
    for path in [m for m in models if m != EMBEDDED] + [p for p in param_files if p != DEFAULTS] + a.scenario:
        if not os.path.isfile(path):
            sys.exit("flight: no such file: %s" % path)
    for k, prm in enumerate(p for p in param_files if p != DEFAULTS):
        why = check_params(a.sim, a.scenario[0], prm, os.path.join(a.work, "params-check-%d" % k))
        if why:
            sys.exit("flight: %s: %s" % (prm, why))
    names = {m: (EMBEDDED if m == EMBEDDED else "m%d-%s" % (i, os.path.basename(m)))
             for i, m in enumerate(models)}
    seeds = range(a.first_seed, a.first_seed + a.seeds)
    runs = {}  # (variant, scenario stem) -> [(seed, the run's future)]
    outs = []  # every run's folder, in table order
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        for m in models:
            for k, prm in enumerate(param_files):
                variant = variant_name(m, prm)
                folder = names[m] if prm == DEFAULTS else "%s-p%d-%s" % (names[m], k, os.path.basename(prm))
                for sc in a.scenario:
                    stem = os.path.splitext(os.path.basename(sc))[0]
                    folders = [os.path.join(a.work, folder, "%s-%d" % (stem, seed)) for seed in seeds]
                    outs += folders
                    runs[(variant, stem)] = [(seed, pool.submit(fly, a.sim, sc, m, prm, seed, out))
                                             for seed, out in zip(seeds, folders)]
    results = {key: summarise([(seed, job.result()) for seed, job in jobs]) for key, jobs in runs.items()}
    print("\n".join(table(results)))
    if a.mine:
        lines = [line for out in outs for line in mined_lines(out)]
        with open(a.mine, "w") as f:
            f.write("# frames with a box on nothing or a drone missed (tools/eval/flight.py --mine): "
                    "kestrel-sim --render-frames\n")
            f.write("# models: %s; parameters: %s; seeds %d-%d\n" % (", ".join(models), ", ".join(param_files),
                                                                   seeds[0], seeds[-1]))
            f.writelines(line + "\n" for line in lines)
        print("flight: %d frames the detector got wrong in %s" % (len(lines), a.mine))
    if a.json:
        with open(a.json, "w") as f:
            json.dump([dict(model=m, scenario=sc, **s) for (m, sc), s in results.items()], f, indent=1)
    return 1 if any(s["failed_runs"] for s in results.values()) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
