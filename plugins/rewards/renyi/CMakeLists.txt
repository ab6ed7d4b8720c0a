infosched_add_plugin(infosched_reward_renyi SOURCES renyi_reward.cpp
  OUTPUT_DIRECTORY ${INFOSCHED_PLUGIN_OUTPUT_DIR} INSTALL)
