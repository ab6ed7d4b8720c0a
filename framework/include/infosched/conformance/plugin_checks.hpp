#pragma once
// Runs the conformance checks of a plugin's kind on an object created from a
// loaded plugin: what `infosched plugins check` does for every plugin in a
// library.

#include <map>
#include <string>

#include "infosched/conformance/checks.hpp"
#include "infosched/plugin/plugin_registry.hpp"

namespace infosched::conformance {

// Creates the plugin with its defaults, overridden by `given` (a required
// parameter must be given), and runs the checks for its kind on it. Then
// creates it once more per parameter with that one changed to another value
// its schema allows (every other as before), so a value read only on some
// branch is read too: a plugin that reads a parameter it did not declare, or
// refuses a value its schema allows, fails "instantiate_with_each_parameter_changed".
// A plugin with a required parameter not given fails "instantiate" naming
// it; a factory that throws fails a check carrying the message.
CheckReport check_plugin(const PluginInfo& plugin, const std::map<std::string, ParameterValue>& given = {});

// A value of `spec` other than `from` that its constraints allow, if one is
// easy to name (numbers: twice, half or the middle of the range; booleans:
// the other; strings: another choice). None for free strings and lists.
std::optional<ParameterValue> another_allowed_value(const ParameterSpec& spec, const ParameterValue& from);

}  // namespace infosched::conformance
