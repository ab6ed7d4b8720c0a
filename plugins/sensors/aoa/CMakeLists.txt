infosched_add_plugin(infosched_sensor_aoa SOURCES aoa_sensor.cpp
  OUTPUT_DIRECTORY ${INFOSCHED_PLUGIN_OUTPUT_DIR} INSTALL)
set_source_files_properties(aoa_sensor.cpp PROPERTIES COMPILE_OPTIONS "${INFOSCHED_ARRAY_KERNEL_FLAGS}")
