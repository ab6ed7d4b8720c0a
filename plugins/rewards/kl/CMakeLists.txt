infosched_add_plugin(infosched_reward_kl SOURCES kl_reward.cpp
  OUTPUT_DIRECTORY ${INFOSCHED_PLUGIN_OUTPUT_DIR} INSTALL)
