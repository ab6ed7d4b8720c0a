# The MPI failure test (tests/integration/mpi_test.py): paper experiment A
# with a test search plugin that throws at about one decision in fifty, so
# some realisation on some rank fails. The run must stop with a message on
# rank 0 naming the realisation, write no summary, and not hang.
description: "Paper experiment A: sensor type and orientation"
experiment:
  name: type_orientation
  realisations: 2
  seed: 9        # realisation 0 runs through, realisation 1 fails: under
                 # mpirun -n 2 the failure comes from rank 1
  threads: 2
scenario:
  duration_s: 60
  scan_period_s: 2
  targets:
    - name: T1
      initial_state: [500, 50, 3500, -40]   # [x, vx, y, vy] m, m/s
      process_noise_q: 1
tracker:
  process_noise_q: 1          # m^2/s^3, the CV model of paper §II (as the truth's)
  birth:
    components: 12            # N_r: C_r about 0.1 over [r_min, r_max]
    min_range_m: 100
    max_range_m: 6000
    velocity_std_mps: 50
    rate_hz: 0.001
  max_hypotheses: 20
  hypothesis_ratio: 0.001
  death_after_s: 6
metrics:
  time_step_s: 1
  ospa_cutoff_m: 500
  ospa_order: 2
  average_from_s: 10          # summary averages skip the initial transient
  windows:                    # paired comparisons against the first policy
    - {name: last_40s, from_s: 20, to_s: 60}
platforms:
  - name: S1
    motion: {type: static, position: [1000, 1000]}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 3}
      - plugin: tdoa
        params: {sigma_ns: 6, r_m: 50}
  - name: S2
    motion: {type: static, position: [2500, 2000]}
    sensors:
      - plugin: aoa
        params: {sigma_deg: 3}
      - plugin: tdoa
        params: {sigma_ns: 6, r_m: 50}
policies:
  - name: fails_sometimes
    search: {plugin: fails_sometimes, params: {probability: 0.02}}
    actions:
      - {platform: S1, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: [0]}}}
      - {platform: S2, sensors: [aoa, tdoa], settings: {tdoa: {orientation_deg: [0]}}}
