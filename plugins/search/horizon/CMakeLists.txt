find_package(Ceres 2.1 REQUIRED)
infosched_add_plugin(infosched_search_horizon SOURCES horizon_search.cpp LINK_LIBRARIES Ceres::ceres
  OUTPUT_DIRECTORY ${INFOSCHED_PLUGIN_OUTPUT_DIR} INSTALL)
