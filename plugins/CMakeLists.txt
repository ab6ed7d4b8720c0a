# Built-in plugins: each its own shared library, built only against the public
# infosched::core API with infosched_add_plugin(), exactly as out of tree.
add_subdirectory(sensors/aoa)
add_subdirectory(sensors/tdoa)
add_subdirectory(sensors/range_rate)
add_subdirectory(rewards/renyi)
add_subdirectory(rewards/kl)
add_subdirectory(rewards/montecarlo)
add_subdirectory(search/fixed)
add_subdirectory(search/random)
add_subdirectory(search/coordinate)
add_subdirectory(search/joint)
add_subdirectory(search/weighted_best)
add_subdirectory(search/nlopt)
add_subdirectory(search/horizon)

# Each built-in is checked as an out-of-tree plugin is: `infosched plugins
# check` on its library, from CTest (infosched_add_plugin_test).
if(INFOSCHED_BUILD_TESTS)
  foreach(plugin infosched_sensor_aoa infosched_sensor_tdoa infosched_sensor_range_rate
                 infosched_reward_renyi infosched_reward_kl
                 infosched_reward_montecarlo infosched_search_fixed infosched_search_random
                 infosched_search_coordinate infosched_search_joint infosched_search_weighted_best
                 infosched_search_nlopt infosched_search_horizon)
    infosched_add_plugin_test(${plugin})
  endforeach()
endif()
