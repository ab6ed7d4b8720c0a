"""One function per kind of page a registered study writes (scripts/studies.yaml
names it as `table`): each takes the study (studies.Study: its steps and their
outputs) and returns the page's markdown."""
import csv
import json
import math
import os
import re
import statistics

from . import tables
from .tables import fmt, mean_interval, policy_summary, runs_rows, summary


def _runs(study):
    """(folder, config) of every run step and of every sweep step's points."""
    found = []
    for step in study.steps:
        if step.kind == "run":
            found.append((step.path, step.target))
        elif step.kind == "sweep":
            # A config swept in several named steps says which step a table is.
            label = f"{step.target} ({step.name})" if "name" in step.settings else step.target
            found += [(p, label) for p, _ in step.points()]
    return found


def _bench_medians(path):
    with open(path) as f:
        return [b for b in json.load(f)["benchmarks"] if b.get("aggregate_name") == "median"]


def paper(study):
    return "\n".join(tables.paper_table(d, config) for d, config in _runs(study))


def stress(study):
    runs = _runs(study)
    dirs, labels = [d for d, _ in runs], [c for _, c in runs]
    return tables.gain_table(dirs, labels) + "\n" + "\n".join(tables.stress_table(d, c) for d, c in runs)


def alpha(study):
    step = study.sweeps()[0]
    with open(os.path.join(step.path, "sweep.csv")) as f:
        rows = [r for r in csv.DictReader(f) if r["policy"] == "S2"]
    runs = rows[0]["realisations"] if rows else "?"
    key = "policies[S2].reward.params.alpha"
    lines = [f"S2's RMS against the Renyi order ({runs} realisations per point)", "",
             "| alpha | RMS over [10, 60] s (m) | 95% interval (m) | GOSPA (m) | NEES |", "|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r[key]} | {float(r['rms_position_m']):.2f} | {float(r['rms_ci95_low_m']):.2f} – "
                     f"{float(r['rms_ci95_high_m']):.2f} | {float(r['gospa_m']):.2f} ± {float(r['gospa_ci95_m']):.2f} | "
                     f"{float(r['nees_mean']):.2f} |")
    return "\n".join(lines) + "\n"


def horizon(study):
    runs = [(s.path, s.target) for s in study.steps if s.kind == "run"]
    out = ["# Long-horizon planner: documented runs", "",
           "Plots (rms.png, paths_*.png) under results/studies/horizon/.", ""]
    out += ["\n".join(tables.paper_table(d, config) for d, config in runs)]
    out += ["Stand-off (paper B, 300 m): closest approach of C1 and C2 to a true target over every realisation "
            "and metric time:", ""]
    for step in study.steps:
        if step.name.startswith("stand_off_"):
            out.append("- " + re.sub(r" \(at least.*", "", step.output().strip()))
    out += ["", "Decision benchmarks on paper B's belief at 30 s (the coordinate policy's run; two controlled "
            "platforms and the scripted one; the planner starts from the grid's best action and its previous "
            "plan), 5 repetitions, medians:", "", "```"]
    out += [line for line in study.step("decisions").output().splitlines() if "_median" in line]
    out.append("```")
    return "\n".join(out) + "\n"


def long_run(study):
    step = study.sweeps()[0]
    point = step.points()[0][0]
    s = summary(point)
    name = os.path.splitext(os.path.basename(step.target))[0]
    return "\n".join([f"# {name} at {s['runs']} realisations", "", tables.stress_table(point, step.target),
                      tables.nees_spread(os.path.join(point, "runs.csv"))])


def vanishing_seeds(study):
    seeds = [s for s in study.sweeps() if s.name.startswith("seed_")]
    dirs = [s.points()[0][0] for s in seeds]
    labels = [f"{s.target}, seed {summary(d)['seed']}" for s, d in zip(seeds, dirs)]
    out = [tables.gain_table(dirs, labels), "\n".join(tables.stress_table(d, c) for d, c in zip(dirs, labels))]
    long = summary(study.step("long").points()[0][0])
    p = long["policies"][0]
    low, high = p["rms_over_pcrlb_paired_ci95"]
    out.append(f"renyi alone, {long['runs']} realisations, seed {long['seed']}: RMS / PCRLB (paired) "
               f"{p['rms_over_pcrlb_paired']:.2f} ({low:.2f}–{high:.2f}), mean NEES {p['nees_mean']:.2f}, "
               f"right at the end {p['final_cardinality_correct']:.3f}\n")
    lines = ["| seed | policy | median realisation MSE (m²) | mean MSE without the two worst (m²) | "
             "worst realisation: MSE (m²), NEES |", "|---|---|---|---|---|"]
    for d in dirs:
        seed = summary(d)["seed"]
        rows = runs_rows(d, "renyi")
        mse = sorted(float(r["mean_squared_position_error_m2"]) for r in rows)
        worst = max(rows, key=lambda r: float(r["mean_squared_position_error_m2"]))
        without = fmt(statistics.fmean(mse[:-2]), 1) if len(mse) > 2 else "–"
        lines.append(f"| {seed} | renyi | {statistics.median(mse):.1f} | {without} | "
                     f"{worst['realisation']}: {float(worst['mean_squared_position_error_m2']):.0f}, "
                     f"{float(worst['nees_mean']):.1f} |")
    out.append("\n".join(lines) + "\n")
    off_points = dict((v, p) for p, v in study.step("no_take_back").points())
    lines = ["take_back on against off, renyi: RMS / PCRLB (paired, 95%), and the per-realisation GOSPA "
             "difference on − off (m, 95%)", "",
             "| seed | on | off | GOSPA on − off (m) | GOSPA's false tracks per time bin, on / off | "
             "its localisation (m), on / off |", "|---|---|---|---|---|---|"]
    for step, d in zip(seeds, dirs):
        off_dir = off_points[step.name]
        on = {r["realisation"]: r for r in runs_rows(d, "renyi")}
        off = {r["realisation"]: r for r in runs_rows(off_dir, "renyi")}
        s_on, s_off = policy_summary(summary(d), "renyi"), policy_summary(summary(off_dir), "renyi")
        diff, half = mean_interval([float(on[k]["gospa_m"]) - float(off[k]["gospa_m"]) for k in on if k in off])

        def ratio(s):
            return (f"{s['rms_over_pcrlb_paired']:.2f} ({s['rms_over_pcrlb_paired_ci95'][0]:.2f}–"
                    f"{s['rms_over_pcrlb_paired_ci95'][1]:.2f})")

        def parts(key, style):
            return " / ".join(format(s["gospa_parts"][key], style) for s in (s_on, s_off))
        lines.append(f"| {summary(d)['seed']} | {ratio(s_on)} | {ratio(s_off)} | {diff:+.2f} ± {half:.2f} | "
                     f"{parts('false', '.3f')} | {parts('localisation_m', '.1f')} |")
    out.append("\n".join(lines) + "\n")
    return "\n".join(out)


def variants(study):
    out = []
    for step in study.sweeps():
        runs = summary(step.points()[0][0])["runs"]
        out.append(tables.variants_table(step.path, f"{step.name} ({runs} realisations)"))
    return "Wall times on 2 threads.\n\n" + "\n".join(out)


def undetected_weight(study):
    """Per swept config and weight, the weighted policy's gain over random
    (paired, summary.json's whole averaging window), its first track of a
    target appearing mid-run and its decision time."""
    key = "policies[renyi].undetected_weight"
    lines = []
    for step in study.sweeps():
        with open(os.path.join(step.path, "sweep.csv")) as f:
            weights = [r[key] for r in csv.DictReader(f) if r["policy"] == "renyi"]
        first = summary(step.points()[0][0])
        lines += [f"### {step.target} ({first['runs']} realisations, seed {first['seed']})", "",
                  "| undetected_weight | GOSPA − random (m, 95%) | MSE − random (m², 95%) | first track (s, 95%) "
                  "| GOSPA missed part | decision median / p99 (µs) |", "|---|---|---|---|---|---|"]
        for (point, _), weight in zip(step.points(), weights):
            s = summary(point)
            p = policy_summary(s, "renyi")
            paired = p["paired_vs_random"]["all"]
            first_track = p["time_to_first_track"]
            delay = (f"{first_track['mean_s']:.1f} ± {first_track['ci95_s']:.1f}"
                     if first_track.get("appearing_targets") else "–")
            lines.append(f"| {weight} | {paired['gospa_difference_m']:.1f} ± "
                         f"{paired['gospa_difference_ci95_m']:.1f} | {paired['mse_difference_m2']:.0f} ± "
                         f"{paired['mse_difference_ci95_m2']:.0f} | {delay} | {p['gospa_parts']['missed']:.3f} | "
                         f"{p['decision_time_us']['median']:.0f} / {p['decision_time_us']['p99']:.0f} |")
        lines.append("")
    return "\n".join(lines)


def split_cost(study):
    first = summary(study.sweeps()[0].points()[0][0])
    lines = [f"Paper B, {first['runs']} realisations, {first['threads']} threads (wall and figures from summary.json): "
             "wall / RMS (m) / RMS over PCRLB (paired) / right at the end.", "",
             "| policy | pieces by weight (default) | every component up to max_pieces | no splitting |",
             "|---|---|---|---|"]
    for step in study.sweeps():
        cells = []
        for point, _ in step.points():
            s = summary(point)
            p = s["policies"][0]
            cells.append(f"{s['wall_s']:.1f} s / {p['rms_position_m']:.2f} / {p['rms_over_pcrlb_paired']:.3f} / "
                         f"{100 * p['final_cardinality_correct']:.1f}%")
        lines.append(f"| {step.name} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def paired_comparison(base_dir, new_dir, label):
    """Two runs of one config on the same seed, paired per realisation: per
    policy base -> new and the MSE difference new - base with its interval."""
    base, new = summary(base_dir), summary(new_dir)
    out = [f"### {label} ({base['runs']} realisations; wall {base['wall_s']:.1f} -> {new['wall_s']:.1f} s)", "",
           "| policy | RMS / PCRLB | mean NEES | RMS (m) | GOSPA (m) | right at end | MSE new − base (m², 95%) | changed |",
           "|---|---|---|---|---|---|---|---|"]
    for b in base["policies"]:
        n = policy_summary(new, b["name"])
        # A figure without a value (no target to pair, as under clutter alone) is a dash.
        shown = lambda v, style: "–" if v is None else format(v, style)  # noqa: E731
        cells = [f"{shown(b[k], style)} → {shown(n[k], style)}"
                 for k, style in (("rms_over_pcrlb_paired", ".3f"), ("nees_mean", ".2f"), ("rms_position_m", ".2f"),
                                 ("gospa_m", ".2f"), ("final_cardinality_correct", ".3f"))]
        # Realisations without an error to pair (no target present) are left out.
        before = {r["realisation"]: float(r["mean_squared_position_error_m2"]) for r in runs_rows(base_dir, b["name"])
                  if r["mean_squared_position_error_m2"]}
        after = {r["realisation"]: float(r["mean_squared_position_error_m2"]) for r in runs_rows(new_dir, b["name"])
                 if r["mean_squared_position_error_m2"]}
        diff = [after[k] - before[k] for k in before if k in after]
        paired = "–"
        if diff:
            mean, half = mean_interval(diff)
            paired = f"{mean:+.1f} ± {half:.1f}"
        changed = sum(1 for d in diff if abs(d) > 1e-9)
        out.append(f"| {b['name']} | " + " | ".join(cells) + f" | {paired} | {changed} / {len(diff)} |")
    return "\n".join(out) + "\n"


def ray_update_reach(study):
    out = []
    for name, sigma in (("close_range_1deg", "1"), ("close_range_2.9deg", "2.9")):
        out += [f"One bearing update of one component (position std 4.4 m), its receiver 3 to 10 prior stds away, "
                f"bearing noise {sigma} deg (`python3 -m infosched_tools.close_range_update`: the split unscented "
                "update against the exact posterior's moments; position NEES 2 is consistent):", "",
                study.step(name).output()]
    out += ["The toolbox's bearings-only demo (1000 runs, seed 2; the published UKF figure is 0.113):", "",
            "| reach | RMSE (mean over runs) | median | worst run | mean NEES |", "|---|---|---|---|---|"]
    for label, folder in (("default", "default"), ("10 std", "fixed_10"), ("3 std", "fixed_3")):
        r = json.loads(study.step(f"score_{folder}").output())
        out.append(f"| {label} | {r['rmse_mean']:.4f} | {r['rmse_median']:.4f} | {r['rmse_max']:.3f} | "
                   f"{r['nees_mean']:.2f} |")
    out += ["", "The default reach (base: 10 std whatever the noise, tracker.ray_update.curvature_at_least=0) on the "
            "scenarios; one build, same seeds, paired per realisation (base → new).", ""]
    for step in study.sweeps():
        points = dict((v, p) for p, v in step.points())
        seed = summary(points["default"])["seed"]
        out.append(paired_comparison(points["fixed_10"], points["default"], f"{step.name}, seed {seed}"))
    return "\n".join(out)


def whole_runs(study):
    dirs = [(s.target, s.points()[0][0]) for s in study.sweeps()]
    lines = ["Whole runs on 2 threads (wall time from summary.json)", "",
             "| config | realisations | policies | wall (s) |", "|---|---|---|---|"]
    for config, d in dirs:
        s = summary(d)
        lines.append(f"| {config} | {s['runs']} | {len(s['policies'])} | {s['wall_s']:.1f} |")
    lines += ["", "Decision latency per policy (µs, median / p99, from the run's log histogram):", "",
              "| config | policy | median | p99 |", "|---|---|---|---|"]
    for config, d in dirs:
        for p in summary(d)["policies"]:
            lines.append(f"| {config} | {p['name']} | {p['decision_time_us']['median']:.0f} | "
                         f"{p['decision_time_us']['p99']:.0f} |")
    return "\n".join(lines) + "\n"


def serve_latency(study):
    def result(name):
        with open(os.path.join(study.out, name + ".json")) as f:
            return json.load(f)
    lines = ["`infosched serve` fed one realisation's stream (`simulate --stream`) by one client over loopback TCP "
             "(python/infosched_tools/serve_latency.py), on this machine. Decision latency is serve's own "
             "(`latency_us`); the round trip is the client's, from sending `decide` to reading its reply, which "
             "as fast as it goes includes the queue of lines sent before it.", "",
             "| stream | replay | decisions | latency median / p99 / max (µs) | round trip median / p99 (µs) | "
             "lines / s | resident memory (MB) | errors |", "|---|---|---|---|---|---|---|---|"]
    for case, label in (("paper_b", "paper B, scheduled"), ("clutter", "moving_sensor_choice, renyi")):
        for speed, how in (("1x", "1×"), ("10x", "10×"), ("max", "as fast as it goes")):
            r = result(f"{case}_{speed}")
            memory = r["resident_mb"]
            lines.append(f"| {label} | {how} | {r['decisions']} | {r['latency_us']['median']:.0f} / "
                         f"{r['latency_us']['p99']:.0f} / {r['latency_us']['max']:.0f} | "
                         f"{r['round_trip_us']['median']:.0f} / {r['round_trip_us']['p99']:.0f} | "
                         f"{r['lines_per_s']:.0f} | {memory[0][1]:.1f} → {memory[-1][1]:.1f} | {r['errors']} |")
    soak = result("soak")
    memory = soak["resident_mb"]
    tenth = memory[max(1, len(memory) // 10)]
    lines += ["", f"Soak: paper B's stream repeated, shifted in time, until {soak['soak']} measurements went in "
              f"({soak['lines']} lines, {soak['decisions']} decisions) in {soak['wall_s']:.0f} s: latency median "
              f"{soak['latency_us']['median']:.0f} µs, p99 {soak['latency_us']['p99']:.0f} µs; resident memory "
              f"{memory[0][1]:.1f} MB at the start, {tenth[1]:.1f} MB after {tenth[0]} lines, "
              f"{memory[-1][1]:.1f} MB at the end."]
    return "\n".join(lines) + "\n"


def peak_memory(study):
    step = study.sweeps()[0]
    lines = [f"Peak memory of `infosched run {step.target} --threads 2` (every policy), from each run's "
             "summary.json (peak_memory_mb: the process's own getrusage).", "",
             "| realisations | peak memory (MB) | wall (s) |", "|---|---|---|"]
    for point, _ in step.points():
        s = summary(point)
        lines.append(f"| {s['runs']} | {s['peak_memory_mb']:.1f} | {s['wall_s']:.0f} |")
    return "\n".join(lines) + "\n"


def mpi_scaling(study):
    t = {s.name: s.wall_s() for s in study.steps}
    out = study.out
    for layout in ("k1_t2", "k2_t1"):
        for f in ("timeseries.csv", "runs.csv", "actions.csv", "paths.csv"):
            with open(os.path.join(out, "k1_t1", f), "rb") as a, open(os.path.join(out, layout, f), "rb") as b:
                if a.read() != b.read():
                    raise SystemExit(f"mpi_scaling: {layout}/{f} differs from the single-thread run")
    runs = summary(os.path.join(out, "k1_t1"))["runs"]
    work = t["k1_t1"] - t["setup_k1"]
    lines = [f"Paper experiment B (`configs/paper/trajectory.yaml`), {runs} realisations, 4 policies, on this "
             "machine (wall time of the whole command, launcher included). Every layout wrote the same "
             "timeseries.csv, runs.csv, actions.csv and paths.csv.", "",
             "| layout | wall (s) | speed-up over 1 × 1 |", "|---|---|---|"]
    for key, label in (("k1_t1", "1 process × 1 thread"), ("k1_t2", "1 process × 2 threads"),
                       ("k2_t1", "mpirun -n 2 × 1 thread")):
        lines.append(f"| {label} | {t[key]:.1f} | {t['k1_t1'] / t[key]:.2f} |")
    lines += ["", f"Fixed cost (one realisation): {t['setup_k1']:.2f} s as one process, {t['setup_k2']:.2f} s under "
              "mpirun -n 2 (launcher and MPI start-up included).",
              f"Aggregating the {runs} records alone (a `--resume` with every record there): {t['aggregate']:.2f} s.",
              f"Work: {work:.1f} core-seconds for {runs} realisations, {work / runs * 1000:.0f} ms each."]
    return "\n".join(lines) + "\n"


def team_scaling(study):
    rows = []
    for b in _bench_medians(study.step("bench").path + ".json"):
        m = int(b["run_name"].split("team_m")[1][:2])
        rows.append((m, b["p50_us"], b["p99_us"], b["evaluations"], b["belief_components"]))
    rows.sort()
    xs = [math.log(r[0]) for r in rows]
    ys = [math.log(r[1]) for r in rows]
    n = len(xs)
    slope = (n * sum(x * y for x, y in zip(xs, ys)) - sum(xs) * sum(ys)) / (n * sum(x * x for x in xs) - sum(xs) ** 2)
    lines = ["One coordinate-search decision against the team size (Google Benchmark, median of the repetitions "
             "of each benchmark's per-decision median)", "",
             "| platforms m | decision median (µs) | p99 (µs) | reward evaluations | belief components |",
             "|---|---|---|---|---|"]
    lines += [f"| {m} | {p50:.0f} | {p99:.0f} | {ev:.0f} | {comp:.0f} |" for m, p50, p99, ev, comp in rows]
    lines += ["", f"Log-log slope of the median against m: **{slope:.2f}** (linear in m: 1)."]
    return "\n".join(lines) + "\n"


def benchmarks(study):
    """Google Benchmark's console table without the means and spreads: the
    medians are the figures to quote."""
    kept = [line for line in study.step("bench").output().splitlines()
            if not re.search(r"_(mean|stddev|cv) ", line)]
    return f"# {os.cpu_count()} cores; medians are the figures to quote\n" + "\n".join(kept) + "\n"


def python_rewards(study):
    return study.step("python_rewards").output()


def callgrind(study):
    parts = [("tracker updates (MultiBernoulliMixtureTracker::update)", "infosched::MultiBernoulliMixtureTracker::update("),
             ("  of which UKF updates", "ukf_update.cpp:infosched::ukf_update("),
             ("  of which the nonlinearity test and splitting", "infosched::split_for_update("),
             ("  of which mixture reduction", "gaussian_mixture.cpp:infosched::GaussianMixture::reduce("),
             ("scheduling decisions (Run::decide)", "Run::decide("),
             ("  of which the closed-form reward", "closed_form_reward.cpp:infosched::ClosedFormReward::evaluate("),
             ("seeding keyed generators (make_keyed_generator)", "random.cpp:infosched::make_keyed_generator("),
             ("Cramér–Rao bound (position_bound_mse)", "position_bound.cpp:infosched::position_bound_mse(")]
    lines = study.step("annotated").output().splitlines()
    out = ["`valgrind --tool=callgrind infosched run configs/paper/trajectory.yaml --runs 2 --threads 1 --policy "
           "scheduled`; inclusive shares of all instructions.", "", "| part | share |", "|---|---|"]
    for label, key in parts:
        share = next((m.group(1) for line in lines if key in line and not line.lstrip().startswith("=>")
                      for m in [re.match(r"\s*[\d,]+ \(\s*([\d.]+)%\)", line)] if m), None)
        out.append(f"| {label} | {share + '%' if share else '–'} |")
    return "\n".join(out) + "\n"
