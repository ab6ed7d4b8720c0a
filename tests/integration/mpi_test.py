#!/usr/bin/python3
"""`mpirun -n K infosched run` against single-process runs.

    mpi_test.py MPIRUN INFOSCHED PAPER_A PAPER_B FAILING_CONFIG TEST_PLUGIN_DIR OUT_DIR

1. Paper experiment A, 40 realisations: mpirun -n 2 (1 thread per rank) and
   -n 3 (2 threads per rank, more ranks than cores) give the single-process
   run's timeseries.csv, runs.csv, actions.csv and paths.csv byte for byte,
   and its summary.json but for the timing figures and the thread count.
2. A rank killed mid-run (SIGKILL) ends the job, leaves no summary, and
   `mpirun ... --resume` completes it to the single-process figures.
3. A realisation that throws on rank 1: rank 0 names the rank and the
   realisation, the job stops (no hang) with a non-zero status, and no
   summary is written.
4. A sweep (two points of paper A) under mpirun -n 2 writes the
   single-process sweep's sweep.csv and per-point outputs; `sweep --resume`
   reuses every point's records and gives the same table.
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import time

TIMING = {"wall_s", "cpu_s", "decision_time_us", "peak_memory_mb", "threads"}
OUTPUTS = ["timeseries.csv", "runs.csv", "actions.csv", "paths.csv"]
MPI = ["--allow-run-as-root", "--oversubscribe"]


def strip(summary, ignore=()):
    summary = {k: v for k, v in summary.items() if k not in TIMING and k not in ignore}
    summary["policies"] = [{k: v for k, v in p.items() if k not in TIMING} for p in summary["policies"]]
    return summary


def same_outputs(a, b, ignore=()):
    problems = []
    for name in OUTPUTS:
        with open(os.path.join(a, name), "rb") as f, open(os.path.join(b, name), "rb") as g:
            if f.read() != g.read():
                problems.append(f"{name} differs")
    with open(os.path.join(a, "summary.json")) as f, open(os.path.join(b, "summary.json")) as g:
        if strip(json.load(f), ignore) != strip(json.load(g), ignore):
            problems.append("summary.json differs beyond timing")
    return problems


def run(cmd, **kw):
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600, **kw)


def rank_pids(rank, marker):
    """Processes of this job (marker in the command line) with the given MPI rank."""
    pids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/cmdline", "rb") as f:
                cmdline = f.read().decode(errors="replace")
            with open(f"/proc/{entry}/environ", "rb") as f:
                env = f.read().decode(errors="replace").split("\0")
        except OSError:
            continue
        if marker in cmdline and "run" in cmdline and f"OMPI_COMM_WORLD_RANK={rank}" in env:
            pids.append(int(entry))
    return pids


def main(argv):
    mpirun, program, paper_a, paper_b, failing, plugin_dir, out = argv[1:8]
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    failures = []

    # 1. Byte-identical outputs for any rank and thread count.
    base = [program, "run", paper_a, "--runs", "40", "--no-plot"]
    single = os.path.join(out, "a_single")
    run(base + ["--threads", "2", "--out", single]).check_returncode()
    for ranks, threads in [(2, 1), (3, 2)]:
        where = os.path.join(out, f"a_mpi{ranks}x{threads}")
        r = run([mpirun, *MPI, "-n", str(ranks), *base, "--threads", str(threads), "--out", where])
        if r.returncode != 0:
            failures.append(f"mpirun -n {ranks} failed: {r.stderr[-2000:]}")
            continue
        if f"ran on {ranks} MPI ranks" not in r.stdout:
            failures.append(f"mpirun -n {ranks}: rank 0 does not say it ran on {ranks} ranks:\n{r.stdout}")
        failures += [f"-n {ranks} x {threads} threads: {p}" for p in same_outputs(single, where)]
        print(f"paper A, 40 realisations: mpirun -n {ranks}, {threads} threads per rank: compared")

    # 2. Kill rank 1 midway, then resume under MPI.
    # Enough realisations that rank 1 is still busy when it is killed: with 12
    # the job sometimes finished first on a loaded machine.
    runs_b = 48
    base_b = [program, "run", paper_b, "--runs", str(runs_b), "--no-plot", "--policy", "random", "--policy", "scheduled"]
    single_b = os.path.join(out, "b_single")
    run(base_b + ["--threads", "2", "--out", single_b]).check_returncode()
    broken = os.path.join(out, "b_killed")
    records = os.path.join(broken, "records")
    job = subprocess.Popen([mpirun, *MPI, "-n", "2", *base_b, "--threads", "1", "--out", broken],
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    killed = False
    deadline = time.time() + 120
    while time.time() < deadline and job.poll() is None:
        if os.path.isdir(records) and len([f for f in os.listdir(records) if f.endswith(".json")]) >= 2:
            for pid in rank_pids(1, broken):
                os.kill(pid, signal.SIGKILL)
                killed = True
            if killed:
                break
        time.sleep(0.01)
    try:
        job.wait(timeout=120)
    except subprocess.TimeoutExpired:
        job.kill()
        failures.append("the job did not end after rank 1 was killed (hang)")
    done = sorted(f for f in os.listdir(records) if f.endswith(".json")) if os.path.isdir(records) else []
    if not killed or job.returncode == 0 or len(done) >= runs_b:
        failures.append(f"rank 1 was not killed midway (killed={killed}, exit {job.returncode}, {len(done)} records); "
                        "give it more realisations")
    if os.path.exists(os.path.join(broken, "summary.json")):
        failures.append("a job with a killed rank left a summary.json")
    print(f"paper B: rank 1 killed with {len(done)} of {runs_b} records, mpirun exit {job.returncode}")
    r = run([mpirun, *MPI, "-n", "2", *base_b, "--threads", "1", "--out", broken, "--resume"])
    if r.returncode != 0:
        failures.append(f"the resumed MPI run failed: {r.stderr[-2000:]}")
    else:
        line = [l for l in r.stdout.splitlines() if l.startswith("resumed ")]
        if not line or int(line[0].split()[1]) != len(done):
            failures.append(f"the resumed run should reuse the {len(done)} records: {line}")
        failures += [f"resumed under MPI: {p}" for p in same_outputs(single_b, broken)]
        print("paper B: resumed under MPI, compared with the single-process run")

    # 3. A realisation that fails on rank 1.
    failed = os.path.join(out, "failing")
    env = dict(os.environ, INFOSCHED_PLUGIN_PATH=plugin_dir)
    start = time.time()
    try:
        r = run([mpirun, *MPI, "-x", "INFOSCHED_PLUGIN_PATH", "-n", "2", program, "run", failing, "--threads", "1",
                 "--no-plot", "--out", failed], env=env)
        expected = "infosched: failure: rank 1: realisation 1: fails_sometimes: injected failure"
        if r.returncode == 0:
            failures.append("a job whose realisation failed exited 0")
        if expected not in r.stderr:
            failures.append(f"rank 0 should report '{expected}'; stderr was:\n{r.stderr[-3000:]}")
        if os.path.exists(os.path.join(failed, "summary.json")):
            failures.append("a failed job wrote summary.json")
        partial = [f for f in os.listdir(os.path.join(failed, "records")) if not f.endswith(".json")] \
            if os.path.isdir(os.path.join(failed, "records")) else []
        if partial:
            failures.append(f"a failed job left partial files: {partial}")
        print(f"failing realisation on rank 1: exit {r.returncode} after {time.time() - start:.1f} s")
    except subprocess.TimeoutExpired:
        failures.append("a job whose realisation failed hung")

    # 4. Sweeps over the ranks, and resumed.
    sweep = [program, "sweep", paper_a, "--set", "policies[S2].reward.params.alpha=0.3,0.7", "--runs", "10",
             "--no-plot"]
    single_sweep, mpi_sweep = os.path.join(out, "sweep_single"), os.path.join(out, "sweep_mpi")
    run(sweep + ["--threads", "2", "--out", single_sweep]).check_returncode()
    r = run([mpirun, *MPI, "-n", "2", *sweep, "--threads", "1", "--out", mpi_sweep])
    if r.returncode != 0:
        failures.append(f"the MPI sweep failed: {r.stderr[-2000:]}")
    else:
        if r.stdout.count("== point_00") != 1:
            failures.append("the MPI sweep should announce each point once (rank 0 only)")
        with open(os.path.join(single_sweep, "sweep.csv"), "rb") as f, \
                open(os.path.join(mpi_sweep, "sweep.csv"), "rb") as g:
            if f.read() != g.read():
                failures.append("the MPI sweep's sweep.csv differs from the single-process one")
        for point in ("point_00", "point_01"):
            # The summaries name their point's config, which lives in each sweep's own folder.
            failures += [f"sweep {point}: {p}" for p in same_outputs(os.path.join(single_sweep, point),
                                                                  os.path.join(mpi_sweep, point), ("config",))]
        print("sweep of 2 points under mpirun -n 2: compared")
    r = run(sweep + ["--threads", "2", "--out", single_sweep, "--resume"])
    resumed = [l for l in r.stdout.splitlines() if l.startswith("resumed ")]
    if r.returncode != 0 or resumed != ["resumed 10 of 10 realisations from " +
                                        os.path.join(single_sweep, p, "records") for p in ("point_00", "point_01")]:
        failures.append(f"sweep --resume should reuse every point's 10 records: {resumed} (exit {r.returncode})")
    with open(os.path.join(mpi_sweep, "sweep.csv"), "rb") as f, open(os.path.join(single_sweep, "sweep.csv"), "rb") as g:
        if f.read() != g.read():
            failures.append("the resumed sweep's sweep.csv differs")

    for f in failures:
        print("FAIL:", f)
    if not failures:
        print("MPI runs match single-process runs")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
