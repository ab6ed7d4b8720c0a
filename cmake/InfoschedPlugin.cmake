# infosched_add_plugin(<name> SOURCES <src>... [OUTPUT_DIRECTORY <dir>] [INSTALL])
#
# Builds one infosched plugin library: a shared module against the public
# infosched::core API, with hidden visibility so that only the manifest alias
# (INFOSCHED_PLUGIN_LIBRARY) is exported. Works the same in-tree and for an
# out-of-tree plugin after find_package(infosched CONFIG).
function(infosched_add_plugin name)
  cmake_parse_arguments(ARG "INSTALL" "OUTPUT_DIRECTORY" "SOURCES;LINK_LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "infosched_add_plugin(${name}): SOURCES is required")
  endif()
  add_library(${name} MODULE ${ARG_SOURCES})
  if(TARGET infosched::core)
    target_link_libraries(${name} PRIVATE infosched::core)
  else()
    target_link_libraries(${name} PRIVATE infosched_core)
  endif()
  if(ARG_LINK_LIBRARIES)
    target_link_libraries(${name} PRIVATE ${ARG_LINK_LIBRARIES})
  endif()
  if(TARGET infosched_warnings)
    target_link_libraries(${name} PRIVATE infosched_warnings)
  endif()
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY})
  endif()
  if(ARG_INSTALL AND DEFINED INFOSCHED_PLUGIN_INSTALL_DIR)
    # Installed plugins sit in <libdir>/infosched/plugins, two levels below the core.
    set_target_properties(${name} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${name} LIBRARY DESTINATION ${INFOSCHED_PLUGIN_INSTALL_DIR})
  endif()
endfunction()

# infosched_add_plugin_test(<plugin target> [SOURCES <test.cpp>...]
#                           [PARAMS <[plugin.]key=value>...])
#
# Enrols a plugin library's conformance checks in CTest, in one line:
#  - <target>.plugins_check runs `infosched plugins check` on the built library
#    (with --param for each of PARAMS): every plugin in it, its manifest, and
#    the checks of its kind with its defaults and with each parameter changed;
#  - with SOURCES, a GoogleTest program built from them against the typed
#    conformance suites, with INFOSCHED_PLUGIN_FILE defined as the library's
#    path, so a source holds one line per plugin:
#      INFOSCHED_SENSOR_CONFORMANCE(ExampleRange, "example_range");
# A macro around the function, so enable_testing() takes effect in the
# caller's directory (it sets a variable there).
macro(infosched_add_plugin_test)
  enable_testing()
  _infosched_add_plugin_test(${ARGN})
endmacro()

function(_infosched_add_plugin_test target)
  cmake_parse_arguments(ARG "" "" "SOURCES;PARAMS" ${ARGN})
  if(TARGET infosched::infosched)
    set(cli infosched::infosched)
  elseif(TARGET infosched)
    set(cli infosched)
  else()
    message(FATAL_ERROR "infosched_add_plugin_test(${target}): no infosched program target")
  endif()
  set(params)
  foreach(p IN LISTS ARG_PARAMS)
    list(APPEND params --param ${p})
  endforeach()
  add_test(NAME ${target}.plugins_check COMMAND ${cli} plugins check $<TARGET_FILE:${target}> ${params})
  if(ARG_SOURCES)
    find_package(GTest REQUIRED)
    add_executable(${target}_conformance ${ARG_SOURCES})
    if(TARGET infosched::core)
      target_link_libraries(${target}_conformance PRIVATE infosched::core GTest::gtest_main)
    else()
      target_link_libraries(${target}_conformance PRIVATE infosched_core GTest::gtest_main)
    endif()
    target_compile_definitions(${target}_conformance PRIVATE INFOSCHED_PLUGIN_FILE="$<TARGET_FILE:${target}>")
    add_dependencies(${target}_conformance ${target})
    include(GoogleTest)
    gtest_discover_tests(${target}_conformance)
  endif()
endfunction()
