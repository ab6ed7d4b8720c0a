"""Two builds (or two option sets of one build) on the same seeds.

    scripts/compare.py metrics BASE NEW [--case CONFIG:RUNS[:SEED]]... [--base-set K=V]... [--new-set K=V]... [--out DIR]
    scripts/compare.py outputs BASE NEW RUNS CONFIG...
    scripts/compare.py benchmarks BASE_BENCH NEW_BENCH [--filter F] [--rounds N]

BASE and NEW are infosched binaries; each runs with the core library and
plugins of its own build tree (LD_LIBRARY_PATH is set to its ../lib), so
build the commit before a change in a git worktree, or copy a build's bin/
and lib/ before rebuilding. The same binary twice with --new-set (or
--base-set) compares config options instead of builds.

metrics: per case and policy base -> new for RMS / PCRLB (paired), mean NEES,
RMS, GOSPA and the share right at the end, the paired difference of the
realisations' mean squared position error (new - base, 95% interval) and how
many realisations changed at all. Truth, clutter and noise are keyed by
realisation, so a realisation's error is paired across the builds even where
their closed loops part. The default cases are the suite's hardest.

outputs: whether the two give the same results: every CSV byte for byte and
summary.json but for its timing fields; exits 1 if anything differs.

benchmarks: Google Benchmark medians of 5 repetitions, the two binaries
alternately for each round, so that both see the same machine.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

from . import studies
from .pages import paired_comparison

DEFAULT_CASES = [
    "configs/stress/vanishing_under_platform.yaml:400:5",
    "configs/stress/vanishing_under_platform.yaml:400:6",
    "configs/stress/vanishing_under_platform.yaml:400:8",
    "configs/stress/heavy_clutter.yaml:400",
    "configs/stress/mixed.yaml:100",
    "configs/stress/low_detection.yaml:100",
    "configs/stress/crossing.yaml:100",
    "configs/paper/trajectory.yaml:200",
]
TIMING = ("time", "_us", "cpu", "seconds", "memory", "rss", "wall", "per_s", "host", "threads", "started", "version")


def own_build(binary):
    """The environment that makes a binary load its own build's libraries."""
    return studies.own_build(os.path.dirname(os.path.abspath(binary)))


def run(binary, config, runs, out, sets=(), seed=None):
    command = [binary, "run", config, "--runs", str(runs), "--no-plot", "--out", out]
    for change in sets:
        command += ["--set", change]
    if seed is not None:
        command += ["--seed", str(seed)]
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=own_build(binary))
    if done.returncode != 0:
        sys.exit(f"{binary} failed on {config}:\n{done.stderr[-2000:]}")


def metrics(args):
    for case in args.case or DEFAULT_CASES:
        parts = case.split(":")
        config, runs = parts[0], int(parts[1])
        seed = int(parts[2]) if len(parts) > 2 else None
        label = os.path.splitext(os.path.basename(config))[0] + (f", seed {seed}" if seed is not None else "")
        tag = label.replace(", seed ", "_seed_")
        base, new = os.path.join(args.out, "base", tag), os.path.join(args.out, "new", tag)
        run(args.base, config, runs, base, args.base_set, seed)
        run(args.new, config, runs, new, args.new_set, seed)
        print("\n" + paired_comparison(base, new, label))
    return 0


def without_timing(value):
    if isinstance(value, dict):
        return {k: without_timing(x) for k, x in value.items() if not any(t in k for t in TIMING)}
    if isinstance(value, list):
        return [without_timing(x) for x in value]
    return value


def outputs(args):
    status = 0
    with tempfile.TemporaryDirectory() as work:
        for config in args.configs:
            name = os.path.splitext(os.path.basename(config))[0]
            dirs = {which: os.path.join(work, which, name) for which in ("base", "new")}
            run(args.base, config, args.runs, dirs["base"])
            run(args.new, config, args.runs, dirs["new"])
            for f in sorted(os.listdir(dirs["base"])):
                if not f.endswith(".csv"):
                    continue
                with open(os.path.join(dirs["base"], f), "rb") as a, open(os.path.join(dirs["new"], f), "rb") as b:
                    same = a.read() == b.read()
                print(f"{name}/{f}: {'identical' if same else 'DIFFERS'}")
                status |= not same
            a, b = (without_timing(json.load(open(os.path.join(d, "summary.json")))) for d in dirs.values())
            print(f"{name}/summary.json: {'identical but for timing fields' if a == b else 'DIFFERS'}")
            status |= a != b
    return int(status)


def benchmarks(args):
    for path in (args.base, args.new):
        if not os.access(path, os.X_OK):
            sys.exit(f"{path}: not an executable benchmark binary")
    for r in range(1, args.rounds + 1):
        for which, bench in (("base", args.base), ("new", args.new)):
            done = subprocess.run([bench, f"--benchmark_filter={args.filter}", "--benchmark_repetitions=5",
                                   "--benchmark_report_aggregates_only=true"], capture_output=True, text=True,
                                  env=own_build(bench), check=True)
            for line in done.stdout.splitlines():
                if "_median" in line:
                    cells = line.split()
                    print(f"round {r} {which} {cells[0]} {cells[1]} {cells[2]} {cells[-1]}")
    return 0


def main(argv=None):
    parser = argparse.ArgumentParser(prog="scripts/compare.py", description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="action", required=True)
    m = sub.add_parser("metrics", help="tracking figures side by side, paired per realisation")
    m.add_argument("base")
    m.add_argument("new")
    m.add_argument("--out", default="results/compare")
    m.add_argument("--case", action="append", help="CONFIG:RUNS[:SEED] (default: the hard cases)")
    m.add_argument("--base-set", action="append", default=[], help="KEY=VALUE for the base's runs")
    m.add_argument("--new-set", action="append", default=[], help="KEY=VALUE for the new's runs")
    o = sub.add_parser("outputs", help="whether the outputs are byte for byte the same")
    o.add_argument("base")
    o.add_argument("new")
    o.add_argument("runs", type=int)
    o.add_argument("configs", nargs="+")
    b = sub.add_parser("benchmarks", help="benchmark medians, the two alternately")
    b.add_argument("base")
    b.add_argument("new")
    b.add_argument("--filter", default="BM_ClosedFormComponentEvaluations")
    b.add_argument("--rounds", type=int, default=2)
    args = parser.parse_args(argv)
    return {"metrics": metrics, "outputs": outputs, "benchmarks": benchmarks}[args.action](args)


if __name__ == "__main__":
    sys.exit(main())
