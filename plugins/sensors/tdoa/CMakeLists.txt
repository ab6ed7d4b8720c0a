infosched_add_plugin(infosched_sensor_tdoa SOURCES tdoa_sensor.cpp
  OUTPUT_DIRECTORY ${INFOSCHED_PLUGIN_OUTPUT_DIR} INSTALL)
