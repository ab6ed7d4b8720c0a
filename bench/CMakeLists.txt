# Google Benchmark kernels. Separate from the tests: timings are measured
# here, never asserted. Run: build/default/bin/infosched_bench
add_executable(infosched_bench sensor_model_bench.cpp math_bench.cpp tracker_bench.cpp reward_bench.cpp)
target_link_libraries(infosched_bench PRIVATE infosched::internal benchmark::benchmark_main infosched_warnings)
target_compile_definitions(infosched_bench PRIVATE
  INFOSCHED_BUILTIN_PLUGIN_DIR="${INFOSCHED_PLUGIN_OUTPUT_DIR}"
  INFOSCHED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(infosched_bench PROPERTIES BUILD_RPATH "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
add_dependencies(infosched_bench infosched_sensor_aoa infosched_sensor_tdoa infosched_search_fixed
  infosched_search_random infosched_search_coordinate infosched_search_weighted_best
  infosched_search_nlopt infosched_reward_renyi infosched_reward_kl infosched_reward_montecarlo)
