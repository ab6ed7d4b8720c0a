find_package(NLopt REQUIRED)
infosched_add_plugin(infosched_search_nlopt SOURCES nlopt_search.cpp LINK_LIBRARIES NLopt::nlopt
  OUTPUT_DIRECTORY ${INFOSCHED_PLUGIN_OUTPUT_DIR} INSTALL)
