#pragma once
// Runs the conformance checks of a plugin's kind on an object created from a
// loaded plugin with its default parameters: what `infosched plugins check`
// does for every plugin in a library.

#include "infosched/conformance/check_result.hpp"
#include "infosched/plugin/plugin_registry.hpp"

namespace infosched::conformance {

// Creates the plugin with its defaults and runs the checks for its kind. A
// plugin with a required parameter gives a failed "instantiate" check naming
// it; a factory that throws gives a failed check carrying the message.
CheckReport check_plugin(const PluginInfo& plugin);

}  // namespace infosched::conformance
