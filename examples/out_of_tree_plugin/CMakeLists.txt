# An infosched plugin built outside the infosched tree, against the installed
# package: find_package(infosched), infosched_add_plugin() and, for its tests,
# infosched_add_plugin_test().
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<infosched prefix>
#   cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.25)
project(example_range_sensor LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(infosched 0.1 CONFIG REQUIRED)

infosched_add_plugin(example_range_sensor SOURCES range_sensor.cpp
  OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_options(example_range_sensor PRIVATE -Wall -Wextra -Wpedantic)

# `infosched plugins check` on the library, with its defaults and with a
# non-default noise, and the typed GoogleTest suites.
infosched_add_plugin_test(example_range_sensor SOURCES range_sensor_conformance_test.cpp
  PARAMS sigma_m=25)
