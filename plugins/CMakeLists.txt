# Built-in plugins: each its own shared library, built only against the public
# infosched::core API with infosched_add_plugin(), exactly as out of tree.
add_subdirectory(sensors/aoa)
add_subdirectory(sensors/tdoa)
add_subdirectory(rewards/renyi)
add_subdirectory(rewards/kl)
add_subdirectory(rewards/montecarlo)
add_subdirectory(search/fixed)
add_subdirectory(search/random)
add_subdirectory(search/grid)
add_subdirectory(search/coordinate)
add_subdirectory(search/joint)
add_subdirectory(search/weighted_best)
add_subdirectory(search/nlopt)
