infosched_add_plugin(infosched_reward_montecarlo SOURCES montecarlo_reward.cpp
  OUTPUT_DIRECTORY ${INFOSCHED_PLUGIN_OUTPUT_DIR} INSTALL)
