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
target_include_directories(infosched_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(infosched_core
  PUBLIC Eigen3::Eigen Boost::headers
  PRIVATE Boost::filesystem yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS}
          infosched_warnings)
# GoogleTest suites are header-only (conformance/gtest/); the checks themselves
# are plain functions in the core library.

add_subdirectory(cli)

install(TARGETS infosched_core EXPORT infoschedTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/infosched DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
