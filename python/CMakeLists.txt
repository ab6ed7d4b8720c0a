# The Python module `infosched`, built when pybind11 is found
# (Debian: pybind11-dev, python3-pybind11). In the build tree it sits in
# <build>/python, importable with PYTHONPATH=<build>/python; the tests there
# run under ctest with pytest (python3-pytest). The asan preset leaves it out:
# a sanitized extension cannot load into an interpreter built without the
# sanitizer runtime.
find_package(Python3 COMPONENTS Interpreter Development.Module)

# A pytest folder as one ctest, when the modules it imports are there.
function(infosched_add_pytest name folder imports pythonpath)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import ${imports}" RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
  if(NOT missing EQUAL 0)
    message(STATUS "infosched: ${name} off (Python lacks one of: ${imports})")
    return()
  endif()
  add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${folder})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${pythonpath};INFOSCHED_BIN=${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}/infosched;INFOSCHED_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

# The tools that read infosched's outputs (python/infosched_tools: the study
# registry's driver, the tables, the diagnostics) are plain Python and need
# no module; their tests run a quick look of a registered study.
if(INFOSCHED_BUILD_TESTS)
  infosched_add_pytest(python.tools ${CMAKE_CURRENT_SOURCE_DIR}/tools_tests "pytest, numpy, yaml"
                       ${CMAKE_CURRENT_SOURCE_DIR})
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_Development.Module_FOUND)
  message(STATUS "infosched: Python module off (pybind11 or the Python headers not found)")
  return()
endif()
message(STATUS "infosched: Python module on (pybind11 ${pybind11_VERSION})")
# One process: the single-process group of a build without MPI.
pybind11_add_module(infosched_python MODULE infosched_module.cpp evaluation_bindings.cpp scheduler_bindings.cpp
                    ${PROJECT_SOURCE_DIR}/framework/app/src/process_group_single.cpp)
set_target_properties(infosched_python PROPERTIES
  OUTPUT_NAME infosched
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
  BUILD_RPATH "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}"
  INSTALL_RPATH "$ORIGIN/../..")
target_link_libraries(infosched_python PRIVATE infosched_app infosched_warnings)
# Installed next to the interpreter's other packages under the prefix.
set(INFOSCHED_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages)
install(TARGETS infosched_python LIBRARY DESTINATION ${INFOSCHED_PYTHON_INSTALL_DIR})

if(INFOSCHED_BUILD_TESTS)
  infosched_add_pytest(python.pytest ${CMAKE_CURRENT_SOURCE_DIR}/tests "pytest, numpy" ${PROJECT_BINARY_DIR}/python)
endif()
