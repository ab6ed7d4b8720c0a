# An infosched plugin built outside the infosched tree, against the installed
# package: all it needs is find_package(infosched) and infosched_add_plugin().
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<infosched prefix>
#   cmake --build build && ctest --test-dir build
#   infosched plugins check build/example_range_sensor.so
cmake_minimum_required(VERSION 3.25)
project(example_range_sensor LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(infosched 0.1 CONFIG REQUIRED)

infosched_add_plugin(example_range_sensor SOURCES range_sensor.cpp
  OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_options(example_range_sensor PRIVATE -Wall -Wextra -Wpedantic)

# The plugin author's conformance test: the installed typed suites, one line.
find_package(GTest REQUIRED)
enable_testing()
add_executable(range_sensor_conformance range_sensor_conformance_test.cpp)
target_link_libraries(range_sensor_conformance PRIVATE infosched::core GTest::gtest_main)
target_compile_definitions(range_sensor_conformance PRIVATE
  PLUGIN_FILE="$<TARGET_FILE:example_range_sensor>")
add_dependencies(range_sensor_conformance example_range_sensor)
include(GoogleTest)
gtest_discover_tests(range_sensor_conformance)
