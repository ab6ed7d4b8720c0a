infosched_add_plugin(infosched_sensor_range_rate SOURCES range_rate_sensor.cpp
  OUTPUT_DIRECTORY ${INFOSCHED_PLUGIN_OUTPUT_DIR} INSTALL)
