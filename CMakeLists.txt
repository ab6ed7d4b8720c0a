cmake_minimum_required(VERSION 3.25)
project(infosched VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Information-driven scheduling and control of passive sensors")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(INFOSCHED_BUILD_TESTS "Build the test suite" ON)
option(INFOSCHED_BUILD_BENCHMARKS "Build the Google Benchmark kernels" ON)
option(INFOSCHED_BUILD_PYTHON "Build the Python module when pybind11 is found" ON)

include(GNUInstallDirs)

# Build-tree layout mirrors the install layout, so the core library finds the
# built-in plugins the same way in both: <libdir>/infosched/plugins.
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(INFOSCHED_PLUGIN_SUBDIR infosched/plugins)
set(INFOSCHED_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/${INFOSCHED_PLUGIN_SUBDIR})
set(INFOSCHED_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/${INFOSCHED_PLUGIN_SUBDIR})

# Debian's interpreter (numpy, matplotlib, pytest and pybind11 come from
# Debian), not one a user's PATH puts first.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Warnings for our own targets only (not for imported ones).
add_library(infosched_warnings INTERFACE)
target_compile_options(infosched_warnings INTERFACE -Wall -Wextra -Wpedantic)

# The array kernels (the closed-form reward's, the sensors'
# linearise_scalar) mark their loops `#pragma omp simd`. -fno-trapping-math
# lets a select over a division or comparison vectorise, -fno-math-errno
# lets sqrt: neither changes a value (no reassociation, no contraction).
set(INFOSCHED_ARRAY_KERNEL_FLAGS -fopenmp-simd -fno-trapping-math -fno-math-errno)

include(cmake/InfoschedPlugin.cmake)

add_subdirectory(framework)
add_subdirectory(plugins)

if(INFOSCHED_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(INFOSCHED_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(INFOSCHED_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()

# Package export: find_package(infosched CONFIG) + infosched_add_plugin().
include(CMakePackageConfigHelpers)
install(EXPORT infoschedTargets NAMESPACE infosched::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/infosched)
# What a plugin project without a build type is built as: the framework's own
# build type when it optimises, else Release.
if(CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo|MinSizeRel)$")
  set(INFOSCHED_PLUGIN_DEFAULT_BUILD_TYPE ${CMAKE_BUILD_TYPE})
else()
  set(INFOSCHED_PLUGIN_DEFAULT_BUILD_TYPE Release)
endif()
configure_package_config_file(cmake/infoschedConfig.cmake.in
  ${PROJECT_BINARY_DIR}/infoschedConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/infosched
  PATH_VARS INFOSCHED_PLUGIN_INSTALL_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/infoschedConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/infoschedConfig.cmake
              ${PROJECT_BINARY_DIR}/infoschedConfigVersion.cmake
              cmake/InfoschedPlugin.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/infosched)
