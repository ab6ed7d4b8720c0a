// A shared library that forgets INFOSCHED_PLUGIN_LIBRARY: no manifest alias.
extern "C" __attribute__((visibility("default"))) int infosched_not_a_manifest() { return 42; }
