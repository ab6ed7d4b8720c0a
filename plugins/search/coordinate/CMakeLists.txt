infosched_add_plugin(infosched_search_coordinate SOURCES coordinate_search.cpp
  OUTPUT_DIRECTORY ${INFOSCHED_PLUGIN_OUTPUT_DIR} INSTALL)
