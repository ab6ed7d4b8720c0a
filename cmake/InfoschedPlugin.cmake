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
