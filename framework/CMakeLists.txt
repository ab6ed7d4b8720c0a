# The core library infosched::core: public headers under include/, sources
# under src/ mirroring them. yaml-cpp stays private (config parsing only).
file(GLOB_RECURSE INFOSCHED_CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(infosched_core SHARED ${INFOSCHED_CORE_SOURCES})
add_library(infosched::core ALIAS infosched_core)
set_target_properties(infosched_core PROPERTIES
  OUTPUT_NAME infosched_core
  EXPORT_NAME core
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_features(infosched_core PUBLIC cxx_std_20)
set_source_files_properties(src/reward/closed_form_reward.cpp PROPERTIES COMPILE_OPTIONS "${INFOSCHED_ARRAY_KERNEL_FLAGS}")
# The SDK (sdk_headers.txt) is what infosched::core offers its users: in the
# build tree a directory of links to exactly those headers, once installed the
# headers themselves. The framework's own program, tests and benchmarks see
# every header through infosched::internal; the plugins, in-tree as out of
# tree, see the SDK alone.
file(STRINGS sdk_headers.txt INFOSCHED_SDK_HEADERS REGEX "^[^#]")
set(INFOSCHED_SDK_INCLUDE ${PROJECT_BINARY_DIR}/sdk/include)
file(REMOVE_RECURSE ${INFOSCHED_SDK_INCLUDE})
foreach(header IN LISTS INFOSCHED_SDK_HEADERS)
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/include/${header})
    message(FATAL_ERROR "framework/sdk_headers.txt lists ${header}, which does not exist")
  endif()
  get_filename_component(dir ${header} DIRECTORY)
  file(MAKE_DIRECTORY ${INFOSCHED_SDK_INCLUDE}/${dir})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/include/${header} ${INFOSCHED_SDK_INCLUDE}/${header} SYMBOLIC)
  install(FILES include/${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${dir})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS sdk_headers.txt)
target_include_directories(infosched_core
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src
  PUBLIC $<BUILD_INTERFACE:${INFOSCHED_SDK_INCLUDE}>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(infosched_internal INTERFACE)
add_library(infosched::internal ALIAS infosched_internal)
target_include_directories(infosched_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(infosched_internal INTERFACE infosched_core)
target_link_libraries(infosched_core
  PUBLIC Eigen3::Eigen Boost::headers
  PRIVATE Boost::filesystem yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS}
          infosched_warnings)
# GoogleTest suites are header-only (conformance/gtest/); the checks themselves
# are plain functions in the core library.

add_subdirectory(app)
add_subdirectory(cli)

install(TARGETS infosched_core EXPORT infoschedTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
