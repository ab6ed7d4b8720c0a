infosched_add_plugin(infosched_search_grid SOURCES grid_search.cpp
  OUTPUT_DIRECTORY ${INFOSCHED_PLUGIN_OUTPUT_DIR} INSTALL)
