include(GoogleTest)
add_subdirectory(plugins)

set(TEST_PLUGIN_DIR ${PROJECT_BINARY_DIR}/test_plugins)
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS unit/*.cpp conformance/*.cpp)
add_executable(infosched_tests ${UNIT_SOURCES})
# yaml-cpp: config_override_test reads the overridden config back.
target_link_libraries(infosched_tests PRIVATE infosched::internal GTest::gtest_main infosched_warnings yaml-cpp)
target_compile_definitions(infosched_tests PRIVATE
  INFOSCHED_TEST_PLUGIN_DIR="${TEST_PLUGIN_DIR}"
  INFOSCHED_BUILTIN_PLUGIN_DIR="${INFOSCHED_PLUGIN_OUTPUT_DIR}"
  INFOSCHED_TEST_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs"
  INFOSCHED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(infosched_tests PROPERTIES BUILD_RPATH "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# The plugins must exist before the tests run.
add_dependencies(infosched_tests infosched_test_no_manifest infosched_test_wrong_abi
  infosched_test_wrong_compiler infosched_test_duplicate_names infosched_test_clashing_name
  infosched_test_manifest_throws infosched_test_test_plugins infosched_test_unoptimised
  infosched_test_reads_undeclared
  infosched_sensor_aoa infosched_sensor_tdoa infosched_sensor_range_rate infosched_search_fixed infosched_search_random
  infosched_reward_renyi infosched_reward_kl infosched_reward_montecarlo
  infosched_search_coordinate infosched_search_joint infosched_search_weighted_best
  infosched_search_nlopt infosched_search_horizon)
gtest_discover_tests(infosched_tests DISCOVERY_TIMEOUT 120
  PROPERTIES ENVIRONMENT "INFOSCHED_PLUGIN_PATH=")

add_subdirectory(integration)
add_subdirectory(docs)
