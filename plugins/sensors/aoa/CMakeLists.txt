infosched_add_plugin(infosched_sensor_aoa SOURCES aoa_sensor.cpp
  OUTPUT_DIRECTORY ${INFOSCHED_PLUGIN_OUTPUT_DIR} INSTALL)
