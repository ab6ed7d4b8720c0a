# Every documented study: what it runs, with which realisations and seeds,
# and the page of docs/data it writes. `scripts/study.py list` shows them,
# `scripts/study.py run NAME` runs one and writes its page (NAME... or all;
# --runs N for a quick look, written elsewhere with --page-to), `scripts/study.py
# page NAME` rewrites the page from results already under results/studies/NAME.
#
# A study's steps run in order, each into results/studies/NAME/<step name>:
#   sweep: CONFIG (or a list, globs allowed; one sweep per config, named by its
#          file unless `name` is given) through `infosched sweep`, with
#          `variants` (NAME: {key.path: value}; default one variant, as_is, the
#          config unchanged), `set` (key.path: [values], swept), `policies`,
#          `runs`, `seed`, `threads`, `plot` (the sweep's plot; off by default)
#   run:   CONFIG through `infosched run`, with its plots (`runs`, `seed`,
#          `policies`, `set` as key.path: value)
#   bench: a Google Benchmark filter over infosched_bench (`repetitions`)
#   command: an argument list ({bin}, {bench}, {python}, {out}, {runs} filled
#          in), its output kept as <name>.txt, its wall time as <name>.wall
# `table` names the function of python/infosched_tools/pages.py that writes
# the page from the steps' outputs; `images` copies files of the results
# (relative to the study's folder) into docs/img.

studies:
  paper:
    about: Both paper experiments (§V), 200 realisations each, with the plots docs/results.md shows
    page: docs/data/paper_results.md
    steps:
      - run: configs/paper/type_orientation.yaml
      - run: configs/paper/trajectory.yaml
    table: paper
    images:
      type_orientation/rms.png: a_rms.png
      type_orientation/actions_S1.png: a_actions_S1.png
      type_orientation/actions_S2.png: a_actions_S2.png
      trajectory/rms.png: b_rms.png
      trajectory/paths_random.png: b_paths_random.png
      trajectory/paths_scheduled.png: b_paths_scheduled.png

  stress:
    about: The stress suite and both paper experiments with the tracker in the loop; every scheduled policy's gain against random
    page: docs/data/stress_results.md
    steps:
      - sweep: [configs/stress/*.yaml, configs/paper/*.yaml]
    table: stress

  alpha:
    about: S2's Renyi order alpha in paper experiment A (the paper fixes 0.5), 200 realisations per point
    page: docs/data/sweep_alpha.md
    steps:
      - sweep: configs/paper/type_orientation.yaml
        set: {"policies[S2].reward.params.alpha": [0.05, 0.1, 0.3, 0.5, 0.7, 0.9, 0.95]}
        plot: true
    table: alpha
    images:
      type_orientation/sweep_rms_position_m.png: sweep_alpha_rms.png

  horizon:
    about: The long-horizon planner on one bearings-only observer (h = 1, 3, 5, 8) and on paper B (h = 3, 5 against the grid), with the decision benchmarks on paper B's belief
    page: docs/data/horizon_results.md
    steps:
      - run: configs/horizon/single_observer.yaml
      - run: configs/horizon/paper_b_planner.yaml
      - command: ["{python}", tests/integration/check_stand_off.py, "{out}/paper_b_planner", scheduled, "0", C1, C2]
        name: stand_off_scheduled
      - command: ["{python}", tests/integration/check_stand_off.py, "{out}/paper_b_planner", horizon3, "0", C1, C2]
        name: stand_off_horizon3
      - command: ["{python}", tests/integration/check_stand_off.py, "{out}/paper_b_planner", horizon5, "0", C1, C2]
        name: stand_off_horizon5
      - command: ["{bench}", --benchmark_filter=planner_belief, --benchmark_repetitions=5,
                  --benchmark_report_aggregates_only=true]
        name: decisions
    table: horizon
    images:
      single_observer/rms.png: horizon_single_observer_rms.png
      single_observer/paths_h1.png: horizon_single_observer_paths_h1.png
      single_observer/paths_h8.png: horizon_single_observer_paths_h8.png

  dense:
    about: A dense scene of six emitters (a close pair, a weaving one, one appearing, one vanishing) and four receivers under clutter - the scheduled policy and the planner at 60 realisations each
    page: docs/data/dense_results.md
    steps:
      - {sweep: configs/dense/dense.yaml, name: scheduled, policies: [random, renyi]}
      - {sweep: configs/dense/dense.yaml, name: planner, policies: [random, horizon3]}
    table: stress

  heavy_clutter_long:
    about: Heavy clutter at 1600 realisations, the scheduled policies, for the tails of RMS/PCRLB and NEES (about 3 minutes)
    page: docs/data/heavy_clutter_long.md
    steps:
      - sweep: configs/stress/heavy_clutter.yaml
        runs: 1600
        policies: [renyi, kl]
    table: long_run

  heavy_clutter_stand_off_long:
    about: The same with the stand-off
    page: docs/data/heavy_clutter_stand_off_long.md
    steps:
      - sweep: configs/stress/heavy_clutter_stand_off.yaml
        runs: 1600
        policies: [renyi, kl]
    table: long_run

  vanishing_seeds:
    about: A target that vanishes under a platform at 400 realisations on three seeds, with and without taking back measurements, then Renyi alone at 2000
    page: docs/data/vanishing_seeds.md
    steps:
      - {sweep: configs/stress/vanishing_under_platform.yaml, name: seed_5, runs: 400, seed: 5}
      - {sweep: configs/stress/vanishing_under_platform.yaml, name: seed_6, runs: 400, seed: 6}
      - {sweep: configs/stress/vanishing_under_platform.yaml, name: seed_8, runs: 400, seed: 8}
      - sweep: configs/stress/vanishing_under_platform.yaml
        name: no_take_back
        runs: 400
        policies: [renyi]
        variants:
          seed_5: {tracker.scan_timing.take_back: false, experiment.seed: 5}
          seed_6: {tracker.scan_timing.take_back: false, experiment.seed: 6}
          seed_8: {tracker.scan_timing.take_back: false, experiment.seed: 8}
      - {sweep: configs/stress/vanishing_under_platform.yaml, name: long, runs: 2000, seed: 11, policies: [renyi]}
    table: vanishing_seeds

  tracker_options:
    about: The tracker's close-range and hypothesis options switched off one at a time, the beam fit leaving out up to three, tracks tentative until their beam is fitted, and missed pulses counted at their beam's times, on paper B and the hard stress cases, 100 realisations, averages from 20 s
    page: docs/data/tracker_options.md
    steps:
      - sweep: [configs/paper/trajectory.yaml, configs/stress/crossing.yaml, configs/stress/mixed.yaml,
                configs/stress/low_detection.yaml, configs/stress/vanishing_under_platform.yaml,
                configs/stress/heavy_clutter.yaml, configs/stress/moving_sensor_choice.yaml,
                configs/stress/close_side_by_side.yaml, configs/stress/close_crossing_slowly.yaml,
                configs/stress/close_converging.yaml]
        runs: 100
        threads: 2
        variants:
          before: {tracker.ray_update.enabled: false, tracker.uncontested_update: branch,
                   tracker.hypothesis_merge_distance: 0, tracker.scan_timing.enabled: false,
                   metrics.average_from_s: 20}
          default: {metrics.average_from_s: 20}
          branch: {tracker.uncontested_update: branch, metrics.average_from_s: 20}
          no_ray: {tracker.ray_update.enabled: false, metrics.average_from_s: 20}
          no_timing: {tracker.scan_timing.enabled: false, metrics.average_from_s: 20}
          no_take_back: {tracker.scan_timing.take_back: false, metrics.average_from_s: 20}
          leave_out_3: {tracker.scan_timing.fit_may_leave_out: 3, metrics.average_from_s: 20}
          tentative_until_beam: {tracker.tentative_until_beam: true, metrics.average_from_s: 20}
          missed_pulses: {tracker.scan_timing.missed_pulses: true, metrics.average_from_s: 20}
    table: variants

  many_targets:
    about: The tracker alone on the many-target suite (4 to 32 emitters, eight static bearing receivers, P_D 1, without and with 0.1 false alarms per second per receiver) - as before (births at the fixed rate, young tracks confirmed at once), births weighed by the undetected intensity, then tracks tentative until their beam is fitted (the suite's configs), and that with clusters or with the beam fit leaving out three - 10 realisations each
    page: docs/data/many_targets.md
    steps:
      - sweep: configs/stress/many_targets/targets_*_static*.yaml
        threads: 2
        variants:
          before: {tracker.undetected.births: false, tracker.tentative_until_beam: false}
          intensity_births: {tracker.tentative_until_beam: false}
          as_configured: {tracker.undetected.births: true}
          clusters: {tracker.clusters: true}
          leave_out_3: {tracker.scan_timing.fit_may_leave_out: 3}
    table: variants

  undetected_weight:
    about: What a policy's undetected_weight buys, swept on a target appearing far away and on targets appearing near the platforms, Renyi against random, 100 realisations per point
    page: docs/data/undetected_weight.md
    steps:
      - sweep: configs/stress/far_appearance.yaml
        policies: [random, renyi]
        set: {"policies[renyi].undetected_weight": [0, 20, 50, 100, 300, 1000]}
      - sweep: configs/stress/moving_sensor_choice.yaml
        runs: 100
        policies: [random, renyi]
        variants:
          region: {tracker.undetected.x_min_m: -1000, tracker.undetected.x_max_m: 5000,
                   tracker.undetected.y_min_m: -1000, tracker.undetected.y_max_m: 5000,
                   tracker.undetected.cell_m: 2000, tracker.undetected.expected_targets: 1,
                   tracker.undetected.appearance_rate_hz: 0.01}
        set: {"policies[renyi].undetected_weight": [0, 20, 50, 100, 300, 1000]}
    table: undetected_weight

  split_cost:
    about: What component splitting costs and buys in paper B (pieces by weight, every piece, none), the grid and NLopt policies
    page: docs/data/split_cost.md
    steps:
      - sweep: configs/paper/trajectory.yaml
        name: scheduled
        policies: [scheduled]
        threads: 2
        variants: &split_variants
          by_weight: {}
          every_piece: {tracker.split.pieces_by_weight: false}
          without: {tracker.split.nonlinearity_threshold: 0}
      - sweep: configs/paper/trajectory.yaml
        name: nlopt
        policies: [nlopt]
        threads: 2
        variants: *split_variants
    table: split_cost

  ray_update_reach:
    about: How far out the ray update reaches - one update against its exact moments at 1 and 2.9 deg, the EKF/UKF toolbox demo at three reaches, the default against a fixed 10 std on ten scenarios (about 12 minutes)
    page: docs/data/ray_update_reach.md
    steps:
      - command: ["{python}", -m, infosched_tools.close_range_update, --sigma-deg, "1", "300", "13.2", "17.6", "22", "26.4", "33", "44"]
        name: close_range_1deg
      - command: ["{python}", -m, infosched_tools.close_range_update, --sigma-deg, "2.8648", "300", "13.2", "17.6", "22", "26.4", "33", "44"]
        name: close_range_2.9deg
      - command: ["{python}", tests/references/toolbox_bearings/generate.py, --runs, "1000", --seed, "2", --out, "{out}/toolbox"]
        name: toolbox_data
      - command: ["{bin}", track, tests/references/toolbox_bearings/config.yaml, --measurements, "{out}/toolbox/measurements.csv",
                  --out, "{out}/toolbox/default"]
        name: toolbox_default
      - command: ["{python}", tests/references/toolbox_bearings/score.py, --truth, "{out}/toolbox/truth.csv",
                  --tracks, "{out}/toolbox/default/tracks.csv"]
        name: score_default
      - command: ["{bin}", track, tests/references/toolbox_bearings/config.yaml, --measurements, "{out}/toolbox/measurements.csv",
                  --out, "{out}/toolbox/fixed_10", --set, tracker.ray_update.curvature_at_least=0]
        name: toolbox_fixed_10
      - command: ["{python}", tests/references/toolbox_bearings/score.py, --truth, "{out}/toolbox/truth.csv",
                  --tracks, "{out}/toolbox/fixed_10/tracks.csv"]
        name: score_fixed_10
      - command: ["{bin}", track, tests/references/toolbox_bearings/config.yaml, --measurements, "{out}/toolbox/measurements.csv",
                  --out, "{out}/toolbox/fixed_3", --set, tracker.ray_update.curvature_at_least=0,
                  --set, tracker.ray_update.receiver_within_std=3]
        name: toolbox_fixed_3
      - command: ["{python}", tests/references/toolbox_bearings/score.py, --truth, "{out}/toolbox/truth.csv",
                  --tracks, "{out}/toolbox/fixed_3/tracks.csv"]
        name: score_fixed_3
      - sweep: [configs/paper/trajectory.yaml, configs/horizon/single_observer.yaml, configs/paper/type_orientation.yaml]
        runs: 200
        variants: &reach_variants
          fixed_10: {tracker.ray_update.curvature_at_least: 0}
          default: {}
      - {sweep: configs/stress/moving_sensor_choice.yaml, runs: 40, variants: *reach_variants}
      - {sweep: configs/stress/heavy_clutter.yaml, runs: 400, variants: *reach_variants}
      - {sweep: configs/stress/vanishing_under_platform.yaml, runs: 400, seed: 5, variants: *reach_variants}
      - sweep: [configs/stress/mixed.yaml, configs/stress/crossing.yaml, configs/stress/low_detection.yaml]
        runs: 100
        variants: *reach_variants
      - {sweep: configs/stress/far_appearance.yaml, runs: 40, variants: *reach_variants}
    table: ray_update_reach

  whole_runs:
    about: Whole-run cost on 2 threads - the mixed stress case at 100 realisations and both paper experiments at 200
    page: docs/data/whole_runs.md
    steps:
      - {sweep: configs/stress/mixed.yaml, runs: 100, threads: 2}
      - {sweep: configs/paper/type_orientation.yaml, runs: 200, threads: 2}
      - {sweep: configs/paper/trajectory.yaml, runs: 200, threads: 2}
    table: whole_runs

  serve_latency:
    about: infosched serve fed over loopback TCP - decision latency (as serve measures it and as the client sees it) and input rate on paper B and moving_sensor_choice (four platforms, clutter) at 1x, 10x and as fast as it goes, and resident memory over a million measurements (about 8 minutes)
    page: docs/data/serve_latency.md
    steps:
      - command: ["{bin}", simulate, configs/paper/trajectory.yaml, --policy, scheduled, --runs, "1", --stream,
                  --no-plot, --out, "{out}/paper_b"]
        name: stream_paper_b
      - command: ["{bin}", simulate, configs/stress/moving_sensor_choice.yaml, --policy, renyi, --runs, "1",
                  --stream, --no-plot, --out, "{out}/clutter"]
        name: stream_clutter
      - command: ["{python}", -m, infosched_tools.serve_latency, "{bin}", configs/paper/trajectory.yaml, scheduled,
                  "{out}/paper_b/streams/r000000.jsonl", --speed, "1", --out, "{out}/paper_b_1x.json"]
        name: paper_b_1x
      - command: ["{python}", -m, infosched_tools.serve_latency, "{bin}", configs/paper/trajectory.yaml, scheduled,
                  "{out}/paper_b/streams/r000000.jsonl", --speed, "10", --out, "{out}/paper_b_10x.json"]
        name: paper_b_10x
      - command: ["{python}", -m, infosched_tools.serve_latency, "{bin}", configs/paper/trajectory.yaml, scheduled,
                  "{out}/paper_b/streams/r000000.jsonl", --out, "{out}/paper_b_max.json"]
        name: paper_b_max
      - command: ["{python}", -m, infosched_tools.serve_latency, "{bin}", configs/stress/moving_sensor_choice.yaml,
                  renyi, "{out}/clutter/streams/r000000.jsonl", --speed, "1", --out, "{out}/clutter_1x.json"]
        name: clutter_1x
      - command: ["{python}", -m, infosched_tools.serve_latency, "{bin}", configs/stress/moving_sensor_choice.yaml,
                  renyi, "{out}/clutter/streams/r000000.jsonl", --speed, "10", --out, "{out}/clutter_10x.json"]
        name: clutter_10x
      - command: ["{python}", -m, infosched_tools.serve_latency, "{bin}", configs/stress/moving_sensor_choice.yaml,
                  renyi, "{out}/clutter/streams/r000000.jsonl", --out, "{out}/clutter_max.json"]
        name: clutter_max
      - command: ["{python}", -m, infosched_tools.serve_latency, "{bin}", configs/paper/trajectory.yaml, scheduled,
                  "{out}/paper_b/streams/r000000.jsonl", --soak, "1000000", --out, "{out}/soak.json"]
        name: soak
    table: serve_latency

  peak_memory:
    about: Peak memory of a run against its realisations (paper A, 500 to 50 000; about 8 minutes and 4 GB of records)
    page: docs/data/peak_memory.md
    steps:
      - sweep: configs/paper/type_orientation.yaml
        threads: 2
        keep_records: false
        variants:
          r500: {experiment.realisations: 500}
          r5000: {experiment.realisations: 5000}
          r50000: {experiment.realisations: 50000}
    table: peak_memory

  mpi_scaling:
    about: Paper B as one process and over two MPI ranks, with the fixed and serial costs; every layout's outputs must agree
    page: docs/data/mpi_scaling.md
    runs: 200
    steps:
      - command: ["{bin}", run, configs/paper/trajectory.yaml, --runs, "1", --threads, "1", --out, "{out}/setup_k1", --no-plot]
        name: setup_k1
      - command: [mpirun, --allow-run-as-root, --oversubscribe, -n, "2", "{bin}", run, configs/paper/trajectory.yaml,
                  --runs, "2", --threads, "1", --out, "{out}/setup_k2", --no-plot]
        name: setup_k2
      - command: ["{bin}", run, configs/paper/trajectory.yaml, --runs, "{runs}", --threads, "1", --out, "{out}/k1_t1", --no-plot]
        name: k1_t1
      - command: ["{bin}", run, configs/paper/trajectory.yaml, --runs, "{runs}", --threads, "2", --out, "{out}/k1_t2", --no-plot]
        name: k1_t2
      - command: [mpirun, --allow-run-as-root, --oversubscribe, -n, "2", "{bin}", run, configs/paper/trajectory.yaml,
                  --runs, "{runs}", --threads, "1", --out, "{out}/k2_t1", --no-plot]
        name: k2_t1
      - command: ["{bin}", run, configs/paper/trajectory.yaml, --runs, "{runs}", --threads, "2", --out, "{out}/k1_t2",
                  --no-plot, --resume]
        name: aggregate
    table: mpi_scaling

  team_scaling:
    about: One coordinate-search decision against the team size m = 2 to 32 (configs/scale) on one belief, and the log-log slope
    page: docs/data/team_scaling.md
    steps:
      - bench: BM_Decision/team_
        repetitions: 3
    table: team_scaling

  benchmarks:
    about: Every kernel and decision benchmark, 5 repetitions (run on an otherwise idle machine)
    page: docs/data/benchmarks.txt
    steps:
      - command: ["{bench}", --benchmark_repetitions=5, --benchmark_report_aggregates_only=true]
        name: bench
    table: benchmarks

  python_rewards:
    about: The Python module's cost per joint configuration
    page: docs/data/python_rewards.txt
    steps:
      - command: ["{python}", bench/python_rewards.py]
        name: python_rewards
    table: python_rewards

  callgrind_b:
    about: Where the time goes in paper B's scheduled policy (callgrind instruction counts, repeatable; needs valgrind)
    page: docs/data/callgrind_b_scheduled.md
    steps:
      - command: [valgrind, --tool=callgrind, "--callgrind-out-file={out}/callgrind.out", "{bin}", run,
                  configs/paper/trajectory.yaml, --runs, "2", --threads, "1", --policy, scheduled, --no-plot,
                  --out, "{out}/run"]
        name: callgrind
      - command: [callgrind_annotate, --inclusive=yes, "{out}/callgrind.out"]
        name: annotated
    table: callgrind
