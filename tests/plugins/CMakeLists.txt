# Deliberately broken (and a few well-formed) plugin libraries for the loader,
# config and conformance tests. Built with the same helper as real plugins.
set(TEST_PLUGIN_DIR ${PROJECT_BINARY_DIR}/test_plugins)
foreach(name no_manifest wrong_abi wrong_compiler duplicate_names clashing_name
             manifest_throws test_plugins reads_undeclared)
  infosched_add_plugin(infosched_test_${name} SOURCES ${name}.cpp OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR})
endforeach()
# A well-formed library compiled without optimisation (the target's -O0 comes
# after the build type's flags, so it wins).
infosched_add_plugin(infosched_test_unoptimised SOURCES unoptimised.cpp OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR})
target_compile_options(infosched_test_unoptimised PRIVATE -O0)
# A file that claims to be a library but is text.
file(WRITE ${TEST_PLUGIN_DIR}/not_a_library.so "this is not a shared library\n")
