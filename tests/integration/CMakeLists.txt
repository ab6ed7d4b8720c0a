# The `infosched` program end to end: exit status and messages for good and
# bad input. Bad input exits 2 and names the file:line:col and key, or the library.
set(TEST_PLUGIN_DIR ${PROJECT_BINARY_DIR}/test_plugins)
set(CONFIGS ${CMAKE_CURRENT_SOURCE_DIR}/../configs)

function(cli_test name exit_code expect)
  cmake_parse_arguments(ARG "" "ENV" "ARGS" ${ARGN})
  add_test(NAME cli.${name}
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:infosched>;${ARG_ARGS}"
            -DEXIT_CODE=${exit_code} "-DEXPECT=${expect}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake)
  set(env "INFOSCHED_PLUGIN_PATH=${ARG_ENV}")
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "${env}")
endfunction()

set(TESTLIB ${TEST_PLUGIN_DIR}/infosched_test_test_plugins.so)
set(BUILTIN ${INFOSCHED_PLUGIN_OUTPUT_DIR})

cli_test(version 0 "infosched 0\\.1\\.0" ARGS --version)
cli_test(bad_usage 2 "frobnicate" ARGS frobnicate)
cli_test(plugins_list 0 "sensor +aoa.*search +fixed.*search +random" ARGS plugins list)
cli_test(plugins_list_json 0 "\"name\": \"sigma_deg\"" ARGS plugins list --json)
cli_test(describe 0 "sigma_deg: a real number in \\(0, 180\\) \\(deg\\), default 3" ARGS plugins describe aoa)
cli_test(describe_unknown 2 "no plugin named 'aoo' \\(did you mean 'aoa'\\?\\)" ARGS plugins describe aoo)
cli_test(check_builtin_sensor 0 "all checks passed" ARGS plugins check ${BUILTIN}/infosched_sensor_aoa.so)
cli_test(check_builtin_search 0 "all checks passed" ARGS plugins check ${BUILTIN}/infosched_search_fixed.so)
cli_test(check_wrong_plugins 1 "FAIL  jacobian_matches_finite_differences.*FAIL  result_inside_action_space" ARGS plugins check ${TESTLIB})
cli_test(check_lazy_optimiser 1 "lazy_optimiser.*FAIL  finds_optimum" ARGS plugins check ${TESTLIB})
cli_test(check_missing_file 2 "nowhere\\.so': file does not exist" ARGS plugins check ${TEST_PLUGIN_DIR}/nowhere.so)
cli_test(check_not_a_library 2 "not_a_library\\.so': not a shared library" ARGS plugins check ${TEST_PLUGIN_DIR}/not_a_library.so)
cli_test(check_no_manifest 2 "does not export the 'infosched_plugins' alias" ARGS plugins check ${TEST_PLUGIN_DIR}/infosched_test_no_manifest.so)
cli_test(check_unoptimised 0 "WARN  warning: .*infosched_test_unoptimised\\.so was compiled without optimisation.*-DCMAKE_BUILD_TYPE=Release.*all checks passed" ARGS plugins check ${TEST_PLUGIN_DIR}/infosched_test_unoptimised.so)
cli_test(list_unoptimised 0 "warning: .*infosched_test_unoptimised\\.so was compiled without optimisation" ARGS plugins list ENV ${TEST_PLUGIN_DIR})
cli_test(check_reads_undeclared 1 "FAIL  instantiate_with_defaults: .*search plugin 'reads_undeclared' has a defect: it reads parameter 'sigma_ms', which it does not declare \\(it declares: sigma_m\\); did you mean 'sigma_m'\\?" ARGS plugins check ${TEST_PLUGIN_DIR}/infosched_test_reads_undeclared.so)
# A read of an undeclared parameter on a branch the defaults never take is
# found by creating the plugin with each parameter changed.
cli_test(check_reads_undeclared_on_a_branch 1 "reads_undeclared_on_a_branch':.*PASS  instantiate_with_defaults.*FAIL  instantiate_with_each_parameter_changed: with robust = true: .*reads parameter 'huber_k', which it does not declare \\(it declares: huber_threshold, robust\\)" ARGS plugins check ${TEST_PLUGIN_DIR}/infosched_test_reads_undeclared.so)
# --param: checked with the given value, read as the declared type; a key no
# plugin declares, or a value of the wrong type, is a clear error.
cli_test(check_with_param 0 "PASS  instantiate_with_given_parameters.*all checks passed" ARGS plugins check ${BUILTIN}/infosched_sensor_aoa.so --param sigma_deg=0.5 --param aoa.detection_probability=0.8)
cli_test(check_param_undeclared 2 "--param 'sigma_m=2': no plugin in the library declares 'sigma_m'; declared: aoa.sigma_deg" ARGS plugins check ${BUILTIN}/infosched_sensor_aoa.so --param sigma_m=2)
cli_test(check_param_wrong_type 2 "parameter 'sigma_deg': cannot read 'wide' as a real number" ARGS plugins check ${BUILTIN}/infosched_sensor_aoa.so --param sigma_deg=wide)
cli_test(check_param_out_of_range 1 "FAIL  instantiate_with_given_parameters: cannot create with the given parameters: .*sigma_deg" ARGS plugins check ${BUILTIN}/infosched_sensor_aoa.so --param sigma_deg=-1)
cli_test(check_wrong_abi 2 "ABI version 999, but this framework uses ABI version [0-9]+;" ARGS plugins check ${TEST_PLUGIN_DIR}/infosched_test_wrong_abi.so)
cli_test(check_duplicate 2 "two plugins share the name 'twin'" ARGS plugins check ${TEST_PLUGIN_DIR}/infosched_test_duplicate_names.so)
cli_test(broken_library_on_path_warns 0 "search +fixed.*warning: .*no_manifest" ARGS plugins list ENV ${TEST_PLUGIN_DIR}/infosched_test_no_manifest.so)

cli_test(validate_good 0 "good\\.yaml: OK \\(2 platform\\(s\\), 2 policies" ARGS validate ${CONFIGS}/good.yaml ENV ${TESTLIB})
cli_test(validate_missing_file 2 "nothing\\.yaml: no such file" ARGS validate ${CONFIGS}/nothing.yaml)
cli_test(validate_directory 2 "is a directory" ARGS validate ${CONFIGS})
cli_test(validate_empty 2 "empty\\.yaml: the file is empty" ARGS validate ${CONFIGS}/bad/empty.yaml)
cli_test(validate_invalid_yaml 2 "invalid_yaml\\.yaml:[0-9]+:[0-9]+: invalid YAML" ARGS validate ${CONFIGS}/bad/invalid_yaml.yaml)
cli_test(validate_not_mapping 2 "not_mapping\\.yaml:1:1: the top level must be a mapping" ARGS validate ${CONFIGS}/bad/not_mapping.yaml)
cli_test(validate_unknown_key 2 "unknown_key\\.yaml:4:3: experiment\\.realisatons: unknown key 'realisatons' \\(did you mean 'realisations'\\?\\)" ARGS validate ${CONFIGS}/bad/unknown_key.yaml)
cli_test(validate_param_unknown 2 "param_unknown\\.yaml:10:[0-9]+: platforms\\[1\\]\\.sensors\\[0\\]\\.params\\.sigma: unknown parameter 'sigma' for sensor plugin 'aoa' \\(did you mean 'sigma_deg'\\?\\)" ARGS validate ${CONFIGS}/bad/param_unknown.yaml)
cli_test(validate_param_range 2 "param_range\\.yaml:10:[0-9]+: platforms\\[1\\]\\.sensors\\[0\\]\\.params\\.sigma_deg: must be a real number in \\(0, 180\\) \\(deg\\), got 0" ARGS validate ${CONFIGS}/bad/param_range.yaml)
cli_test(validate_param_type 2 "param_type\\.yaml:10:[0-9]+: platforms\\[1\\]\\.sensors\\[0\\]\\.params\\.sigma_deg: expected a real number" ARGS validate ${CONFIGS}/bad/param_type.yaml)
cli_test(validate_param_missing 2 "param_missing\\.yaml:[0-9]+:[0-9]+: policies\\[0\\]\\.search\\.params\\.gain: missing required parameter 'gain'" ARGS validate ${CONFIGS}/bad/param_missing.yaml ENV ${TESTLIB})
cli_test(validate_unknown_plugin 2 "unknown_plugin\\.yaml:15:15: policies\\[0\\]\\.search\\.plugin: unknown search plugin 'fixd' \\(did you mean 'fixed'\\?\\); known search plugins: coordinate, fixed, grid, horizon, joint, nlopt, random, weighted_best" ARGS validate ${CONFIGS}/bad/unknown_plugin.yaml)
cli_test(validate_factory_throws 2 "factory_throws\\.yaml:[0-9]+:[0-9]+: .*refused to start: gain and mode do not go together" ARGS validate ${CONFIGS}/bad/factory_throws.yaml ENV ${TESTLIB})

# `infosched simulate` on the paper scenarios: files, plot, statistics, threads.
set(PAPER ${PROJECT_SOURCE_DIR}/configs/paper)
set(SIM_OUT ${PROJECT_BINARY_DIR}/test_output)
cli_test(simulate_type_orientation 0 "plot: .*scenario\\.png" ARGS simulate ${PAPER}/type_orientation.yaml --out ${SIM_OUT}/sim_a --runs 20 --policy random)
cli_test(simulate_trajectory 0 "plot: .*scenario\\.png" ARGS simulate ${PAPER}/trajectory.yaml --out ${SIM_OUT}/sim_b --runs 10 --policy random)
add_test(NAME sim.statistics_type_orientation
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_simulation.py ${SIM_OUT}/sim_a 2 aoa=3:deg tdoa=6:ns)
set_tests_properties(sim.statistics_type_orientation PROPERTIES DEPENDS cli.simulate_type_orientation)
add_test(NAME sim.statistics_trajectory
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_simulation.py ${SIM_OUT}/sim_b 2 aoa=1:deg)
set_tests_properties(sim.statistics_trajectory PROPERTIES DEPENDS cli.simulate_trajectory)
add_test(NAME sim.threads_bit_identical
  COMMAND ${CMAKE_COMMAND} -DINFOSCHED=$<TARGET_FILE:infosched> -DCONFIG=${PAPER}/trajectory.yaml
          -DOUT=${SIM_OUT}/threads -P ${CMAKE_CURRENT_SOURCE_DIR}/simulate_threads.cmake)
cli_test(simulate_unknown_policy 2 "no policy named 'nope'; the config has: baseline, S1, S2, random" ARGS simulate ${PAPER}/type_orientation.yaml --out ${SIM_OUT}/x --policy nope)

# `infosched run` with the tracker in the loop, at fewer realisations than the
# paper: tracker quality against the Cramer-Rao bound and NEES consistency
# (scenario A, baseline), cardinality (scenario B, random velocities, also with
# P_D = 0.9 and 0.2 false alarms per second per sensor).
set(RUN_OUT ${PROJECT_BINARY_DIR}/test_output)
cli_test(run_type_orientation 0 "baseline .*realisations in" ARGS run ${PAPER}/type_orientation.yaml --runs 60 --out ${RUN_OUT}/run_a --no-plot)
add_test(NAME run.tracker_quality_type_orientation
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_summary.py ${RUN_OUT}/run_a
          baseline rms_over_pcrlb_paired "<" 1.2  baseline rms_over_pcrlb_paired ">" 0.8
          baseline final_cardinality_correct ">=" 0.95)
set_tests_properties(run.tracker_quality_type_orientation PROPERTIES DEPENDS cli.run_type_orientation)
# Random is not A's first policy: the summary pairs every policy against it
# too (S2's gain over random is large: about -1500 m^2 in MSE).
add_test(NAME run.paired_against_random_when_it_is_not_first
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_summary.py ${RUN_OUT}/run_a
          S2 paired_vs_random.all.mse_difference_m2 "<" -100  S2 paired_vs_random.all.realisations ">=" 60
          random paired_vs_random.all.gospa_difference_m "<=" 0  random paired_vs_random.all.gospa_difference_m ">=" 0)
set_tests_properties(run.paired_against_random_when_it_is_not_first PROPERTIES DEPENDS cli.run_type_orientation)
# NEES of a 4-D state: the mean of the realisations' time-averaged NEES within
# 3 standard errors (from their own spread) of 4, for every policy of A and B.
foreach(policy baseline S1 S2 random)
  add_test(NAME run.nees_consistent_type_orientation_${policy}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_nees.py ${RUN_OUT}/run_a ${policy} 4)
  set_tests_properties(run.nees_consistent_type_orientation_${policy} PROPERTIES DEPENDS cli.run_type_orientation)
endforeach()
cli_test(run_trajectory 0 "random .*realisations in" ARGS run ${PAPER}/trajectory.yaml --runs 60 --policy random --policy scheduled --out ${RUN_OUT}/run_b --no-plot)
add_test(NAME run.cardinality_trajectory
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_summary.py ${RUN_OUT}/run_b
          random final_cardinality_correct ">=" 0.93)
set_tests_properties(run.cardinality_trajectory PROPERTIES DEPENDS cli.run_trajectory)
# The reported covariance is the expected squared error of the best
# hypothesis' mean over every hypothesis holding the track (it counts the
# association uncertainty, which clutter makes large). Where the alternatives
# are the same track with one update more or less, as when B's scheduled
# platforms close in, that is conservative by a few per cent (mean NEES about
# 3.6 at 60 realisations): down to 0.85 x 4 is accepted, the upper side is not
# relaxed.
foreach(policy random scheduled)
  add_test(NAME run.nees_consistent_trajectory_${policy}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_nees.py ${RUN_OUT}/run_b ${policy} 4 0.85)
  set_tests_properties(run.nees_consistent_trajectory_${policy} PROPERTIES DEPENDS cli.run_trajectory)
endforeach()
cli_test(run_trajectory_clutter 0 "random .*realisations in" ARGS run ${CMAKE_CURRENT_SOURCE_DIR}/../configs/trajectory_clutter.yaml --runs 60 --out ${RUN_OUT}/run_c --no-plot)
add_test(NAME run.cardinality_with_clutter
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_summary.py ${RUN_OUT}/run_c
          random final_cardinality_correct ">=" 0.9  random rms_position_m "<" 100)
set_tests_properties(run.cardinality_with_clutter PROPERTIES DEPENDS cli.run_trajectory_clutter)

# Stand-off: paper B with 300 m for the scheduled policies. Without it the
# coordinate policy's platforms come within metres of a target (run_b above).
# The stand-off holds against the estimate at each t_k + T; the true distance
# between decisions may fall short by the chord's sagitta (a 200 m step on a
# 300 m circle: 17 m) plus the estimate's error early in a run (2 sigma, about
# 80 m): at least 200 m. A continuous search with the constraint (nlopt, the
# planner) flies along that boundary, the grid's correction farther out.
set(STAND_OFF_FLOOR_M 200)
cli_test(run_stand_off 0 "nlopt .*realisations in" ARGS run ${PAPER}/trajectory_stand_off.yaml --runs 20 --out ${RUN_OUT}/stand_off --no-plot)
foreach(policy scheduled weighted_best nlopt)
  add_test(NAME run.stand_off_kept_${policy}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_stand_off.py ${RUN_OUT}/stand_off ${policy} ${STAND_OFF_FLOOR_M} C1 C2)
  set_tests_properties(run.stand_off_kept_${policy} PROPERTIES DEPENDS cli.run_stand_off)
endforeach()
add_test(NAME run.without_stand_off_platforms_close_in
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_stand_off.py ${RUN_OUT}/run_b scheduled --closer-than ${STAND_OFF_FLOOR_M} C1 C2)
set_tests_properties(run.without_stand_off_platforms_close_in PROPERTIES DEPENDS cli.run_trajectory)
# The horizon planner (h = 3) on paper B keeps it too, and runs end to end.
cli_test(run_horizon_b 0 "horizon3 .*realisations in" ARGS run ${PROJECT_SOURCE_DIR}/configs/horizon/paper_b_planner.yaml
  --runs 6 --policy scheduled --policy horizon3 --out ${RUN_OUT}/horizon_b --no-plot)
add_test(NAME run.stand_off_kept_horizon3
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_stand_off.py ${RUN_OUT}/horizon_b horizon3 ${STAND_OFF_FLOOR_M} C1 C2)
set_tests_properties(run.stand_off_kept_horizon3 PROPERTIES DEPENDS cli.run_horizon_b)
# The single-observer problem, short: looking 8 steps ahead beats the myopic
# planner (200 realisations: -31 +- 12% MSE). The paired differences' spread
# (about 430 000 m^2 per realisation) needs some 75 realisations to show that
# gain nine times in ten; 30 were enough before the ray update reached 10 std
# and made the myopic planner's track better (RMS 741 -> 698 m).
cli_test(run_single_observer 0 "h8 .*realisations in" ARGS run ${PROJECT_SOURCE_DIR}/configs/horizon/single_observer.yaml
  --runs 80 --policy h1 --policy h8 --out ${RUN_OUT}/single_observer --no-plot)
add_test(NAME run.looking_ahead_beats_myopic
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_paired_gain.py ${RUN_OUT}/single_observer h8 h1)
set_tests_properties(run.looking_ahead_beats_myopic PROPERTIES DEPENDS cli.run_single_observer)

# The stress suite (configs/stress), short versions. Clutter only: the share
# of realisations with any reported track, at most 1%; the
# 1000 realisations here resolve that to about +-0.3% (binomial).
set(STRESS ${PROJECT_SOURCE_DIR}/configs/stress)
cli_test(run_stress_clutter_only 0 "fixed .*realisations in" ARGS run ${STRESS}/clutter_only.yaml --runs 1000 --out ${RUN_OUT}/stress_clutter_only --no-plot)
add_test(NAME run.stress_clutter_only_reports_no_track
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_false_tracks.py ${RUN_OUT}/stress_clutter_only 0.015)
set_tests_properties(run.stress_clutter_only_reports_no_track PROPERTIES DEPENDS cli.run_stress_clutter_only)
# Mixed platforms, targets that come and go, P_D 0.9, 0.1 false alarms/s per
# receiver: the number of targets right at the end, the scheduled policy's
# GOSPA below random's (paired over 30 realisations), and both policies' mean
# NEES inside [3, 6].
cli_test(run_stress_mixed 0 "renyi .*realisations in" ARGS run ${STRESS}/mixed.yaml --runs 30 --policy random --policy renyi --out ${RUN_OUT}/stress_mixed --no-plot)
add_test(NAME run.stress_mixed_holds_the_targets
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_summary.py ${RUN_OUT}/stress_mixed
          random final_cardinality_correct ">=" 0.9  renyi final_cardinality_correct ">=" 0.9
          random uncovered_share "<" 0.05  renyi paired_vs_random.all.gospa_difference_m "<" -5
          random nees_mean "<" 6  renyi nees_mean "<" 6  random nees_mean ">" 3  renyi nees_mean ">" 3)
set_tests_properties(run.stress_mixed_holds_the_targets PROPERTIES DEPENDS cli.run_stress_mixed)

# Thread-count invariance with the tracker in the loop (clutter, missed
# detections, births and deaths: the mixed stress scenario).
add_test(NAME run.thread_count_invariant_with_tracker
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/thread_invariance_test.py $<TARGET_FILE:infosched>
          ${STRESS}/mixed.yaml ${RUN_OUT}/thread_invariance 6 random kl)

# Peak memory of a run is flat in the number of realisations (before
# streaming, 5000 realisations of paper A took 757 MB).
add_test(NAME run.peak_memory_flat_in_realisations
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_peak_memory.py $<TARGET_FILE:infosched>
          ${PAPER}/type_orientation.yaml baseline 500 ${RUN_OUT}/peak_memory 64)

# `infosched reward CASE.json`.
set(CASES ${CMAKE_CURRENT_SOURCE_DIR}/../configs/reward)
cli_test(reward_case 0 "\"rewards\": \\[[^]]*0\\.0145005" ARGS reward ${CASES}/bearing_case.json)
cli_test(reward_bad_covariance 2 "belief\\.hypotheses\\[0\\]\\.targets\\[0\\]\\.components\\[0\\]\\.covariance: must be symmetric positive definite" ARGS reward ${CASES}/bad_covariance.json)
cli_test(reward_bad_sensor_index 2 "bad_sensor_index\\.json:[0-9]+:[0-9]+: actions\\[0\\]\\[0\\]\\.sensor: must be an integer in \\[0, 1\\], got 5" ARGS reward ${CASES}/bad_sensor_index.json)
cli_test(reward_misspelt_key 2 "lookahead_typo\\.json:[0-9]+:[0-9]+: lookahead_sec: unknown key 'lookahead_sec' \\(did you mean 'lookahead_s'\\?\\)" ARGS reward ${CASES}/lookahead_typo.json)
# Every mutation of a valid case (unknown keys at every level, wrong types,
# non-finite and negative numbers, removed and repeated keys) exits 2 naming the key.
add_test(NAME cli.reward_case_mutations
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reward_case_mutations.py $<TARGET_FILE:infosched>
          ${CASES}/bearing_case.json ${CMAKE_CURRENT_BINARY_DIR}/reward_mutations)
# Per-platform action spaces, top_k, silent platforms and covariance
# shorthands against the same case written out in full.
add_test(NAME cli.reward_case_spaces
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/reward_case_spaces.py $<TARGET_FILE:infosched>
          ${CMAKE_CURRENT_BINARY_DIR}/reward_spaces)
cli_test(reward_missing_file 2 "nowhere\\.json: no such file" ARGS reward ${CASES}/nowhere.json)

# Interrupting a run and resuming it gives the uninterrupted run's figures.
add_test(NAME run.resume_after_kill
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/resume_test.py $<TARGET_FILE:infosched>
          ${PAPER}/trajectory.yaml ${RUN_OUT}/resume 16)

# MPI runs: byte-identical to a single-process run for any rank
# and thread count, resume after a killed rank, and a failing realisation
# reported on rank 0. Only in a build with MPI and a launcher to run it.
if(INFOSCHED_HAVE_MPI AND MPIEXEC_EXECUTABLE)
  add_test(NAME run.mpi_matches_single_process
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/mpi_test.py ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:infosched>
            ${PAPER}/type_orientation.yaml ${PAPER}/trajectory.yaml ${CONFIGS}/mpi/fails_sometimes.yaml
            ${TEST_PLUGIN_DIR} ${RUN_OUT}/mpi)
  set_tests_properties(run.mpi_matches_single_process PROPERTIES TIMEOUT 900)
endif()
# A build without MPI refuses a launcher's job of several processes.
if(NOT INFOSCHED_HAVE_MPI)
  cli_test(run_without_mpi_refuses_a_job 2 "built without MPI" ARGS run ${PAPER}/type_orientation.yaml --runs 2 --no-plot --out ${RUN_OUT}/no_mpi)
  set_tests_properties(cli.run_without_mpi_refuses_a_job PROPERTIES ENVIRONMENT "OMPI_COMM_WORLD_SIZE=2")
endif()

# Bring your own data: malformed trajectory files, and the tutorial config.
set(CSV ${CMAKE_CURRENT_SOURCE_DIR}/../configs/csv)
cli_test(csv_missing_column 2 "missing_column\\.csv:1:1: missing column 'y_m'" ARGS validate ${CSV}/missing_column.yaml)
cli_test(csv_non_number 2 "non_number\\.csv:3:3: x_m: expected a finite number, got 'abc'" ARGS validate ${CSV}/non_number.yaml)
cli_test(csv_backwards 2 "backwards\\.csv:4:1: time_s: time goes backwards" ARGS validate ${CSV}/backwards.yaml)
cli_test(csv_empty 2 "empty\\.csv: the trajectory file is empty" ARGS validate ${CSV}/empty.yaml)
cli_test(tutorial_turning_target 0 "both_aoa .*realisations in" ARGS run ${PROJECT_SOURCE_DIR}/configs/tutorial/turning_target.yaml --runs 10 --out ${RUN_OUT}/turning --no-plot)
# The README's first run: the starter config as a newcomer runs it, with plots.
cli_test(tutorial_starter 0 "renyi .*realisations in" ARGS run ${PROJECT_SOURCE_DIR}/configs/tutorial/starter.yaml --out ${RUN_OUT}/starter)
add_test(NAME run.starter_schedules_better_than_random
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_summary.py ${RUN_OUT}/starter
          renyi paired_vs_random.all.gospa_difference_m "<" -5  renyi final_cardinality_correct ">=" 0.9)
set_tests_properties(run.starter_schedules_better_than_random PROPERTIES DEPENDS cli.tutorial_starter)

# Replay: `track` on `simulate`'s measurements reproduces the closed-loop estimates.
add_test(NAME track.round_trip_type_orientation
  COMMAND ${CMAKE_COMMAND} -DINFOSCHED=$<TARGET_FILE:infosched> -DCONFIG=${PAPER}/type_orientation.yaml -DPOLICY=S2
          -DOUT=${RUN_OUT}/round_trip_a -P ${CMAKE_CURRENT_SOURCE_DIR}/track_round_trip.cmake)
add_test(NAME track.round_trip_trajectory
  COMMAND ${CMAKE_COMMAND} -DINFOSCHED=$<TARGET_FILE:infosched> -DCONFIG=${PAPER}/trajectory.yaml -DPOLICY=scheduled
          -DOUT=${RUN_OUT}/round_trip_b -P ${CMAKE_CURRENT_SOURCE_DIR}/track_round_trip.cmake)
add_test(NAME run.many_targets
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/many_targets.py $<TARGET_FILE:infosched>
          ${PROJECT_SOURCE_DIR}/configs/stress/many_targets/targets_16_static_clutter.yaml ${RUN_OUT}/many_targets)
# A live loop: the offline run's decisions from the same stream, bad lines refused, the journal restored.
add_test(NAME serve.offline_stream
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/serve.py $<TARGET_FILE:infosched> ${PAPER}/trajectory.yaml
          scheduled ${RUN_OUT}/serve)
add_test(NAME serve.check_stream_sensor_choice
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/serve_check.py $<TARGET_FILE:infosched>
          ${PROJECT_SOURCE_DIR}/configs/stress/moving_sensor_choice.yaml renyi ${RUN_OUT}/serve_check_msc)
add_test(NAME serve.check_stream_paper_a
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/serve_check.py $<TARGET_FILE:infosched>
          ${PAPER}/type_orientation.yaml S2 ${RUN_OUT}/serve_check_paper_a)
add_test(NAME serve.check_stream_random
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/serve_check.py $<TARGET_FILE:infosched>
          ${PAPER}/trajectory.yaml random ${RUN_OUT}/serve_check_random)
add_test(NAME run.decision_budget
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/decision_budget.py $<TARGET_FILE:infosched>
          ${PAPER}/trajectory.yaml scheduled ${RUN_OUT}/decision_budget)
cli_test(serve_unknown_policy 2 "no policy named 'schedule' \\(did you mean 'scheduled'\\?\\)" ARGS serve ${PAPER}/trajectory.yaml --policy schedule)
cli_test(serve_bad_listen 2 "serve: --listen takes HOST:PORT \\(an IP address and a port in \\[0, 65535\\]\\), got 'localhost:99999'" ARGS serve ${PAPER}/trajectory.yaml --listen localhost:99999)
cli_test(serve_bad_restore 2 "serve: cannot read the journal" ARGS serve ${PAPER}/trajectory.yaml --restore ${RUN_OUT}/no_such_journal.jsonl)
add_test(NAME track.truth_file
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/track_truth_file.py $<TARGET_FILE:infosched>
          ${PAPER}/trajectory.yaml scheduled ${RUN_OUT}/truth_file)
cli_test(track_bad_log 2 "bad_log\\.csv:2:[0-9]+: no platform named 'nowhere' in the config" ARGS track ${PAPER}/type_orientation.yaml --measurements ${CMAKE_CURRENT_SOURCE_DIR}/../configs/csv/bad_log.csv --out ${RUN_OUT}/bad_log)
cli_test(track_bad_origin 2 "bad_origin\\.csv:2:[0-9]+: origin: unknown 'T9'; allowed: clutter, T1" ARGS track ${PAPER}/type_orientation.yaml --measurements ${CMAKE_CURRENT_SOURCE_DIR}/../configs/csv/bad_origin.csv --out ${RUN_OUT}/bad_origin)
cli_test(track_fractional_realisation 2 "bad_realisation\\.csv:2:1: realisation: expected a whole number >= 0, got '0\\.5'" ARGS track ${PAPER}/type_orientation.yaml --measurements ${CMAKE_CURRENT_SOURCE_DIR}/../configs/csv/bad_realisation.csv --out ${RUN_OUT}/bad_realisation)
cli_test(track_negative_realisation 2 "negative_realisation\\.csv:2:1: realisation: expected a whole number >= 0, got '-1'" ARGS track ${PAPER}/type_orientation.yaml --measurements ${CMAKE_CURRENT_SOURCE_DIR}/../configs/csv/negative_realisation.csv --out ${RUN_OUT}/negative_realisation)
# CRLF and a byte-order mark read as LF; malformed rows exit 2 with line, column and what is allowed.
add_test(NAME cli.track_measurement_log_strict
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/measurement_log_test.py $<TARGET_FILE:infosched>
          ${PAPER}/type_orientation.yaml ${CMAKE_CURRENT_BINARY_DIR}/measurement_log)
# Realisations where the tracker once failed, replayed (tests/configs/hard_cases/README.md).
add_test(NAME track.hard_cases
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hard_case_test.py $<TARGET_FILE:infosched>
          ${CMAKE_CURRENT_SOURCE_DIR}/../configs/hard_cases ${RUN_OUT}/hard_cases)
add_test(NAME track.score_matches_run
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/replay_score_test.py $<TARGET_FILE:infosched>
          ${PROJECT_SOURCE_DIR}/configs/tutorial/turning_target.yaml ${RUN_OUT}/replay_score)

# A change to what crosses the plugin boundary fails unless the ABI number changes with it.
add_test(NAME abi.fingerprint_matches_version
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/abi/abi_fingerprint.py ${PROJECT_SOURCE_DIR}/framework/include
          ${PROJECT_SOURCE_DIR}/tests/abi/fingerprint.txt)

# The plugin SDK's header list is closed under #include (plugins compile against it alone).
# The framework's directories include only those below them (no cycle;
# tracking does not include reward; tests/architecture/layers.py).
add_test(NAME architecture.layers
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/architecture/layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME abi.sdk_headers_closed
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/abi/sdk_headers.py ${PROJECT_SOURCE_DIR}/framework/include
          ${PROJECT_SOURCE_DIR}/framework/sdk_headers.txt)

# The guide's sensor of two dimensions, tracked and scheduled in a run.
add_test(NAME run.guide_range_bearing
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/guide_range_bearing.py --infosched $<TARGET_FILE:infosched>
          --config ${PROJECT_SOURCE_DIR}/tests/configs/guide_range_bearing.yaml
          --out ${CMAKE_CURRENT_BINARY_DIR}/guide_range_bearing)
set_tests_properties(run.guide_range_bearing PROPERTIES
  ENVIRONMENT "INFOSCHED_PLUGIN_PATH=${CMAKE_BINARY_DIR}/tests/docs")

add_test(NAME cli.plugins_new
  COMMAND ${CMAKE_COMMAND} -DINFOSCHED=$<TARGET_FILE:infosched> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/plugins_new
          -P ${CMAKE_CURRENT_SOURCE_DIR}/plugins_new.cmake)

# Sweeps: a bad point stops the sweep before anything runs, naming the point;
# a small sweep writes one row per point and policy; named variants run in
# their own folders; a malformed variant or an unknown policy is refused
# before anything runs.
cli_test(sweep_bad_point 2 "sweep point_01 \\(policies\\[S2\\]\\.reward\\.params\\.alpha=1\\.5\\): .*alpha.*1 of 2 sweep points are invalid; nothing was run"
  ARGS sweep ${PROJECT_SOURCE_DIR}/configs/paper/type_orientation.yaml --set "policies[S2].reward.params.alpha=0.5,1.5"
       --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad --runs 2 --no-plot)
add_test(NAME cli.sweep_table
  COMMAND ${CMAKE_COMMAND} -DINFOSCHED=$<TARGET_FILE:infosched> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/sweep_table
          -DCONFIG=${PROJECT_SOURCE_DIR}/configs/paper/type_orientation.yaml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_table.cmake)
# --resume refuses records made with another build of a plugin.
add_test(NAME cli.resume_refuses_another_build
  COMMAND ${CMAKE_COMMAND} -DINFOSCHED=$<TARGET_FILE:infosched> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/resume_another_build
          -DTESTLIB=${TESTLIB} -DCONFIG=${CONFIGS}/good.yaml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/resume_changed_plugin.cmake)
add_test(NAME cli.sweep_variants
  COMMAND ${CMAKE_COMMAND} -DINFOSCHED=$<TARGET_FILE:infosched> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/sweep_variants
          -DCONFIG=${PROJECT_SOURCE_DIR}/configs/paper/type_orientation.yaml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_variants.cmake)
cli_test(sweep_bad_variant 2 "--variant a: 'alpha' is not key.path=value"
  ARGS sweep ${PROJECT_SOURCE_DIR}/configs/paper/type_orientation.yaml --variant "a:alpha"
       --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_bad_variant --runs 2 --no-plot)
cli_test(sweep_unknown_policy 2 "sweep a \\(the config as it is\\): .*no policy named 'S3'.*nothing was run"
  ARGS sweep ${PROJECT_SOURCE_DIR}/configs/paper/type_orientation.yaml --variant "a:" --policy S3
       --out ${CMAKE_CURRENT_BINARY_DIR}/sweep_unknown_policy --runs 2 --no-plot)

# A run with config values changed (--set): the value takes effect (one
# realisation where the config has more), a section the config lacks is
# added and read as strictly as the file (a bad value and a misspelt section
# name the written config's line), several values are a sweep, and --out is
# required.
set(RUN_SET_CONFIG ${PROJECT_SOURCE_DIR}/configs/paper/type_orientation.yaml)
cli_test(run_set_takes_effect 0 "1 realisations in"
  ARGS run ${RUN_SET_CONFIG} --set experiment.realisations=1 --set tracker.scan_timing.take_back=false
       --out ${CMAKE_CURRENT_BINARY_DIR}/run_set --no-plot)
cli_test(run_set_bad_value 2 "run_set_bad/config\\.yaml:[0-9]+:[0-9]+: tracker\\.scan_timing\\.take_back: "
  ARGS run ${RUN_SET_CONFIG} --set tracker.scan_timing.take_back=maybe --out ${CMAKE_CURRENT_BINARY_DIR}/run_set_bad
       --runs 1 --no-plot)
cli_test(run_set_misspelt_section 2 "config\\.yaml:[0-9]+:[0-9]+: trackr: unknown key 'trackr' \\(did you mean 'tracker'\\?\\)"
  ARGS run ${RUN_SET_CONFIG} --set trackr.max_hypotheses=1 --out ${CMAKE_CURRENT_BINARY_DIR}/run_set_typo
       --runs 1 --no-plot)
cli_test(run_set_several_values 2 "run takes one value \\(several are a sweep: infosched sweep\\)"
  ARGS run ${RUN_SET_CONFIG} --set tracker.max_hypotheses=10,20 --out ${CMAKE_CURRENT_BINARY_DIR}/run_set_two)
cli_test(run_set_needs_out 2 "--set changes the config: give --out"
  ARGS run ${RUN_SET_CONFIG} --set tracker.max_hypotheses=10)
# The changed config of a run, changed again with --out its own folder, would
# be written over the file being read: refused.
cli_test(run_set_over_its_own_config 2 "run_set/config\\.yaml is the config being changed; give another output directory"
  ARGS run ${CMAKE_CURRENT_BINARY_DIR}/run_set/config.yaml --set experiment.realisations=2
       --out ${CMAKE_CURRENT_BINARY_DIR}/run_set --no-plot)
set_tests_properties(cli.run_set_over_its_own_config PROPERTIES DEPENDS cli.run_set_takes_effect)

add_test(NAME cli.simulate_track_set
  COMMAND ${CMAKE_COMMAND} -DINFOSCHED=$<TARGET_FILE:infosched> -DDIR=${CMAKE_CURRENT_BINARY_DIR}/simulate_track_set
          -DCONFIG=${PROJECT_SOURCE_DIR}/configs/paper/trajectory.yaml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/simulate_track_set.cmake)

# A team of 16 controlled platforms and 8 targets runs end to end.
cli_test(run_team_m16 0 "2 realisations in" ARGS run ${PROJECT_SOURCE_DIR}/configs/scale/team_m16.yaml --runs 2
         --out ${CMAKE_CURRENT_BINARY_DIR}/team_m16 --no-plot)

# Published references, regenerated from their descriptions (tests/references):
# label `reference`; each README says the published figure and where the
# tracker stands against it.
add_test(NAME reference.toolbox_bearings
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/../references/toolbox_bearings/check.py
          --infosched $<TARGET_FILE:infosched> --runs 200 --rmse-at-most 0.115)
set_tests_properties(reference.toolbox_bearings PROPERTIES LABELS reference ENVIRONMENT "INFOSCHED_PLUGIN_PATH=")
