# The command line: front-ends over the application layer (framework/app).
add_library(infosched_commands STATIC plugin_commands.cpp validate_command.cpp reference_command.cpp
  simulate_command.cpp run_command.cpp reward_command.cpp track_command.cpp plot_script.cpp sweep_command.cpp
  serve_command.cpp)
add_executable(infosched main.cpp)
# MPI: `mpirun -n K infosched run` spreads realisations over the
# ranks. On when Open MPI is found; a build without it runs as one process.
option(INFOSCHED_WITH_MPI "Build `infosched run` with MPI when an MPI library is found" ON)
if(INFOSCHED_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(INFOSCHED_WITH_MPI AND MPI_CXX_FOUND)
  target_sources(infosched PRIVATE ../app/src/process_group_mpi.cpp)
  target_link_libraries(infosched PRIVATE MPI::MPI_CXX)
  set(INFOSCHED_HAVE_MPI ON CACHE INTERNAL "infosched is built with MPI")
  message(STATUS "infosched: MPI runs on (${MPI_CXX_LIBRARIES})")
else()
  target_sources(infosched PRIVATE ../app/src/process_group_single.cpp)
  set(INFOSCHED_HAVE_MPI OFF CACHE INTERNAL "infosched is built with MPI")
  message(STATUS "infosched: MPI runs off (no MPI library found, or INFOSCHED_WITH_MPI=OFF)")
endif()
target_include_directories(infosched_commands PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(infosched_commands PRIVATE INFOSCHED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(infosched_commands PUBLIC infosched_app infosched::internal CLI11::CLI11 nlohmann_json::nlohmann_json
                                                Boost::filesystem
                                         PRIVATE infosched_warnings)
target_link_libraries(infosched PRIVATE infosched_commands infosched_warnings)
# Find libinfosched_core next to the program in the build tree and once installed.
set_target_properties(infosched PROPERTIES
  BUILD_RPATH "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}"
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
# Exported, so a plugin project can run `infosched plugins check` from CTest
# (infosched_add_plugin_test).
install(TARGETS infosched EXPORT infoschedTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/scripts/infosched_plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/infosched)
