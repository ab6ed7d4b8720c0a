# The plugin guide's code, compiled and tested: docs/writing-a-plugin.md marks
# the blocks to build with <!-- compiled: NAME -->; they are extracted at
# configure time (again whenever the guide changes) and built as a plugin with
# its conformance suite, the way the guide tells an author to.
set(GUIDE ${PROJECT_SOURCE_DIR}/docs/writing-a-plugin.md)
set(SNIPPETS ${CMAKE_CURRENT_BINARY_DIR}/guide)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${GUIDE})
find_package(Python3 REQUIRED COMPONENTS Interpreter)
execute_process(COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/extract_snippets.py ${GUIDE} ${SNIPPETS}
                RESULT_VARIABLE extracted OUTPUT_VARIABLE names ERROR_VARIABLE problem)
if(NOT extracted EQUAL 0)
  message(FATAL_ERROR "docs/writing-a-plugin.md: ${problem}")
endif()
infosched_add_plugin(infosched_guide_sensor SOURCES ${SNIPPETS}/my_sensor.cpp
  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
infosched_add_plugin_test(infosched_guide_sensor SOURCES ${SNIPPETS}/my_conformance_test.cpp
  PARAMS sigma_deg=0.5)
# The guide's sensor of two dimensions, with the one-line conformance test
# the guide shows for the first.
file(CONFIGURE OUTPUT ${SNIPPETS}/my_range_bearing_conformance_test.cpp
  CONTENT "#include \"infosched/conformance/gtest/conformance_suites.hpp\"\n\nINFOSCHED_SENSOR_CONFORMANCE(MyRangeBearing, \"my_range_bearing\");\n")
infosched_add_plugin(infosched_guide_range_bearing SOURCES ${SNIPPETS}/my_range_bearing.cpp
  OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
infosched_add_plugin_test(infosched_guide_range_bearing SOURCES ${SNIPPETS}/my_range_bearing_conformance_test.cpp)

# README, CHANGELOG, docs/, configs and sources say what the software is, not
# how it was made (tests/docs/check_words.py lists the words it refuses).
add_test(NAME docs.no_words_of_the_making
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_words.py ${PROJECT_SOURCE_DIR})

# Every figure docs/results.md and docs/performance.md quote is in a generated
# table of docs/data (or a reference's, or a config's parameter).
add_test(NAME docs.figures_from_generated_tables
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_figures.py ${PROJECT_SOURCE_DIR})

# docs/architecture.md's layer inventory names every public header and every
# header of the application layer, and no directory that is gone.
add_test(NAME docs.architecture_inventory
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_inventory.py ${PROJECT_SOURCE_DIR})
