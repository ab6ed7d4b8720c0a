infosched_add_plugin(infosched_search_joint SOURCES joint_search.cpp
  OUTPUT_DIRECTORY ${INFOSCHED_PLUGIN_OUTPUT_DIR} INSTALL)
