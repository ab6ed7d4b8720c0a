# The application layer: what the front-ends (the `infosched` program, the
# Python module) run, so both run the same code. The process group's
# implementation (process_group_single.cpp, or process_group_mpi.cpp with
# MPI) is each front-end's own.
add_library(infosched_app STATIC src/loaded_experiment.cpp src/experiment_runner.cpp src/sweep_runner.cpp
  src/changed_config.cpp src/distributed_run.cpp src/process_group_common.cpp src/plugin_catalogue.cpp
  src/reward_case_evaluation.cpp src/log_replay.cpp src/world_simulation.cpp src/plugin_templates.cpp
  src/live_loop.cpp src/serve_stream.cpp)
target_include_directories(infosched_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(infosched_app PUBLIC infosched::internal nlohmann_json::nlohmann_json Boost::filesystem
                                    PRIVATE infosched_warnings)
# `plugins new sensor` writes the plugin guide's sensor: extracted from
# docs/writing-a-plugin.md (again whenever the guide changes) into a header.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(INFOSCHED_GUIDE ${PROJECT_SOURCE_DIR}/docs/writing-a-plugin.md)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${INFOSCHED_GUIDE})
execute_process(COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/extract_snippets.py ${INFOSCHED_GUIDE}
                        ${CMAKE_CURRENT_BINARY_DIR}/guide
                RESULT_VARIABLE extracted ERROR_VARIABLE problem OUTPUT_QUIET)
if(NOT extracted EQUAL 0)
  message(FATAL_ERROR "docs/writing-a-plugin.md: ${problem}")
endif()
file(READ ${CMAKE_CURRENT_BINARY_DIR}/guide/my_sensor.cpp GUIDE_SENSOR)
file(READ ${CMAKE_CURRENT_BINARY_DIR}/guide/my_range_bearing.cpp GUIDE_RANGE_BEARING)
configure_file(src/guide_sensor.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/guide_sensor.hpp @ONLY)
target_include_directories(infosched_app PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
