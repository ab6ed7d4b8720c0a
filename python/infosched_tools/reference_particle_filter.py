"""A reference estimate of what a tracker could reach on logged bearings.

Runs a large bootstrap particle filter over `infosched simulate` output of a
single-target scenario of AOA receivers, with the tracker's own model of a
receiver (false alarms at false_alarm_rate_hz, uniform over the bearing
circle; the emitter's detections at P_D / scan period, Gaussian bearing
noise; measurements a Poisson process of both), the truth's CV dynamics and
process noise, and the target known to exist while it does. Its RMS is
an estimate of the minimum mean-square error on those data: if it is far
above the Cramer-Rao bound, the bound is not attainable there and no tracker
will reach it. The filter starts at the target's first detection (the log's
`origin`), from a log-uniform range over the tracker's birth ranges along
that bearing and the birth velocity spread: where the bound starts.

Usage:
  python3 -m infosched_tools.reference_particle_filter CONFIG SIMULATE_DIR [--particles N]
      [--realisations K] [--skip S] [--from-s T] [--to-s T] [--seed S]
      [--known-origins]

SIMULATE_DIR holds truth.csv and measurements.csv (and tracks.csv, if
`simulate --tracks` wrote it: then the tracker's RMS over the same times is
printed next to the filter's). RMS is over metric times (every
metrics.time_step_s) in [from, to) at which the target is present, pooled
over realisations and times (`infosched run` averages each time's RMS over
time instead, so its figure differs a little); the tracker's estimate at a
time is its track nearest the truth within metrics.ospa_cutoff_m.
"""
import argparse
import csv
import math
import sys
from collections import defaultdict

import numpy as np
import yaml


def fail(message):
    sys.exit(f"reference_particle_filter.py: {message}")


def read_model(config_path):
    with open(config_path) as f:
        cfg = yaml.safe_load(f)
    scenario, tracker, metrics = cfg["scenario"], cfg.get("tracker", {}), cfg.get("metrics", {})
    targets = scenario["targets"]
    if len(targets) != 1:
        fail(f"{config_path}: one target expected, found {len(targets)}")
    target = targets[0]
    receivers = {}
    for platform in cfg["platforms"]:
        sensors = platform.get("sensors", [])
        if len(sensors) != 1 or sensors[0]["plugin"] != "aoa":
            fail(f"{config_path}: platform {platform['name']}: one aoa sensor expected")
        params = sensors[0].get("params", {})
        receivers[platform["name"]] = {
            "sigma": math.radians(params.get("sigma_deg", 3.0)),
            "pd": params.get("detection_probability", 1.0),
            "false_alarm_rate_hz": sensors[0].get("false_alarm_rate_hz", 0.0),
        }
    birth = tracker.get("birth", {})
    return {
        "target": target["name"],
        "q": target.get("process_noise_q", tracker.get("process_noise_q")),
        "scan_period_s": target.get("scan_period_s", scenario["scan_period_s"]),
        "receivers": receivers,
        "min_range_m": birth.get("min_range_m", 100.0),
        "max_range_m": birth.get("max_range_m", 10000.0),
        "velocity_std_mps": birth.get("velocity_std_mps", 10.0),
        "time_step_s": metrics.get("time_step_s", 1.0),
        "cutoff_m": metrics.get("ospa_cutoff_m", 500.0),
        "duration_s": scenario["duration_s"],
    }


def read_rows(path):
    by_realisation = defaultdict(list)
    with open(path) as f:
        for row in csv.DictReader(f):
            by_realisation[int(row["realisation"])].append(row)
    return by_realisation


def truth_at(rows, t):
    """Position of the target at t (truth.csv is sampled on a grid that holds
    every metric time); None if absent."""
    for row in rows:
        if abs(float(row["time_s"]) - t) < 1e-9:
            return np.array([float(row["x_m"]), float(row["y_m"])])
    return None


def predict(particles, q, tau, rng):
    if tau <= 0.0:
        return
    # Exact CV transition and its process noise, per axis (x, vx) and (y, vy).
    chol = np.linalg.cholesky(q * np.array([[tau**3 / 3.0, tau**2 / 2.0], [tau**2 / 2.0, tau]]))
    for p, v in ((0, 1), (2, 3)):
        particles[:, p] += tau * particles[:, v]
        noise = rng.standard_normal((particles.shape[0], 2)) @ chol.T
        particles[:, p] += noise[:, 0]
        particles[:, v] += noise[:, 1]


def systematic_resample(particles, weights, rng):
    n = particles.shape[0]
    positions = (rng.random() + np.arange(n)) / n
    index = np.searchsorted(np.cumsum(weights), positions)
    return particles[np.minimum(index, n - 1)].copy()


def run_realisation(model, measurements, truth_rows, from_s, to_s, n, rng, known_origins=False):
    first = next((m for m in measurements if m["origin"] == model["target"]), None)
    if first is None:
        return []
    t = float(first["time_s"])
    rx, ry = float(first["receiver_x_m"]), float(first["receiver_y_m"])
    sigma0 = model["receivers"][first["receiver"]]["sigma"]
    rng_range = np.exp(rng.uniform(math.log(model["min_range_m"]), math.log(model["max_range_m"]), n))
    bearing = float(first["value_0"]) + sigma0 * rng.standard_normal(n)
    particles = np.empty((n, 4))
    particles[:, 0] = rx + rng_range * np.cos(bearing)
    particles[:, 2] = ry + rng_range * np.sin(bearing)
    particles[:, 1] = model["velocity_std_mps"] * rng.standard_normal(n)
    particles[:, 3] = model["velocity_std_mps"] * rng.standard_normal(n)
    weights = np.full(n, 1.0 / n)

    step = model["time_step_s"]
    metric_times = [k * step for k in range(int(math.ceil(from_s / step - 1e-9)), int(to_s / step + 1e-9) + 1)
                    if from_s - 1e-9 <= k * step < to_s - 1e-9 and k * step > t]
    events = [(mt, 0, None) for mt in metric_times]
    events += [(float(m["time_s"]), 1, m) for m in measurements
               if float(m["time_s"]) > t and (not known_origins or m["origin"] == model["target"])]
    events.sort(key=lambda e: (e[0], e[1]))
    if metric_times:
        events = [e for e in events if e[0] <= metric_times[-1]]
    errors = []
    for time_s, kind, m in events:
        predict(particles, model["q"], time_s - t, rng)
        t = time_s
        if kind == 0:
            truth = truth_at(truth_rows, time_s)
            if truth is not None:
                estimate = np.array([weights @ particles[:, 0], weights @ particles[:, 2]])
                variance = (weights @ (particles[:, 0] - estimate[0]) ** 2
                            + weights @ (particles[:, 2] - estimate[1]) ** 2)
                errors.append((time_s, float(np.sum((estimate - truth) ** 2)), float(variance)))
            continue
        receiver = model["receivers"][m["receiver"]]
        d = np.arctan2(particles[:, 2] - float(m["receiver_y_m"]), particles[:, 0] - float(m["receiver_x_m"]))
        e = np.angle(np.exp(1j * (float(m["value_0"]) - d)))
        sigma = receiver["sigma"]
        log_emitter = (math.log(receiver["pd"] / model["scan_period_s"]) - 0.5 * (e / sigma) ** 2
                       - math.log(math.sqrt(2.0 * math.pi) * sigma))
        if known_origins or receiver["false_alarm_rate_hz"] <= 0.0:
            log_likelihood = log_emitter
        else:
            log_likelihood = np.logaddexp(math.log(receiver["false_alarm_rate_hz"] / (2.0 * math.pi)), log_emitter)
        # In logs: a bearing from metres away is so sharp that every
        # particle's likelihood can underflow.
        log_weights = np.log(weights) + log_likelihood
        log_weights -= log_weights.max()
        weights = np.exp(log_weights)
        weights /= weights.sum()
        if 1.0 / np.sum(weights**2) < 0.5 * n:
            particles = systematic_resample(particles, weights, rng)
            weights = np.full(n, 1.0 / n)
    return errors


def tracker_errors(track_rows, truth_rows, times, cutoff):
    by_time = defaultdict(list)
    for row in track_rows:
        by_time[round(float(row["time_s"]), 9)].append(np.array([float(row["x_m"]), float(row["y_m"])]))
    out = {}
    for time_s in times:
        truth = truth_at(truth_rows, time_s)
        tracks = by_time.get(round(time_s, 9), [])
        if truth is None or not tracks:
            continue
        d2 = min(float(np.sum((p - truth) ** 2)) for p in tracks)
        if d2 <= cutoff * cutoff:
            out[time_s] = d2
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("config")
    parser.add_argument("simulate_dir")
    parser.add_argument("--particles", type=int, default=200000)
    parser.add_argument("--realisations", type=int, default=0, help="K realisations (0: all)")
    parser.add_argument("--skip", type=int, default=0, help="start after the first S realisations")
    parser.add_argument("--from-s", type=float, default=None, help="default: metrics.average_from_s")
    parser.add_argument("--to-s", type=float, default=None, help="default: the scenario's duration")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--known-origins", action="store_true",
                        help="use only the target's own measurements, as if every origin were known: "
                             "an estimate of what is reachable without clutter's ambiguity")
    args = parser.parse_args()

    model = read_model(args.config)
    with open(args.config) as f:
        metrics = yaml.safe_load(f).get("metrics", {})
    from_s = args.from_s if args.from_s is not None else metrics.get("average_from_s", 0.0)
    to_s = args.to_s if args.to_s is not None else model["duration_s"] + 1e-9
    measurements = read_rows(f"{args.simulate_dir}/measurements.csv")
    truth = read_rows(f"{args.simulate_dir}/truth.csv")
    try:
        tracks = read_rows(f"{args.simulate_dir}/tracks.csv")
    except FileNotFoundError:
        tracks = None
    realisations = sorted(truth)[args.skip:]
    if args.realisations > 0:
        realisations = realisations[: args.realisations]

    rng = np.random.default_rng(args.seed)
    filter_sq, filter_var, tracker_sq, both_filter_sq, both_tracker_sq = [], [], [], [], []
    per_realisation = []
    for r in realisations:
        errors = run_realisation(model, measurements.get(r, []), truth[r], from_s, to_s, args.particles, rng,
                                 args.known_origins)
        filter_sq += [e for _, e, _ in errors]
        filter_var += [v for _, _, v in errors]
        line = {"realisation": r, "filter_rms_m": math.sqrt(np.mean([e for _, e, _ in errors])) if errors else None}
        if tracks is not None:
            tracked = tracker_errors(tracks.get(r, []), truth[r], [t for t, _, _ in errors], model["cutoff_m"])
            tracker_sq += list(tracked.values())
            for time_s, e, _ in errors:
                if time_s in tracked:
                    both_filter_sq.append(e)
                    both_tracker_sq.append(tracked[time_s])
            line["tracker_rms_m"] = math.sqrt(np.mean(list(tracked.values()))) if tracked else None
        per_realisation.append(line)
        print(line, file=sys.stderr, flush=True)

    print(f"realisations {len(realisations)}, particles {args.particles}, times [{from_s:g}, {to_s:g}) s")
    print(f"reference particle filter RMS {math.sqrt(np.mean(filter_sq)):.2f} m over {len(filter_sq)} times; "
          f"its own posterior says {math.sqrt(np.mean(filter_var)):.2f} m (a filter that has lost the "
          f"target's mode says less than it errs)")
    if tracks is not None and both_tracker_sq:
        print(f"tracker RMS {math.sqrt(np.mean(tracker_sq)):.2f} m over {len(tracker_sq)} times; "
              f"at the times both have: tracker {math.sqrt(np.mean(both_tracker_sq)):.2f} m, "
              f"filter {math.sqrt(np.mean(both_filter_sq)):.2f} m")


if __name__ == "__main__":
    main()
