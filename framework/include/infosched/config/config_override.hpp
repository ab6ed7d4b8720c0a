#pragma once
// Changing values of an experiment config from the command line (`run --set`,
// `sweep --set`):
//   tracker.max_hypotheses=60
//   policies[S2].reward.params.alpha=0.3      (a list element by its name)
//   platforms[0].sensors[1].params.sigma_ns=6 (or by its index)
// A path goes through mappings by key and through lists by [name] or [index];
// its last key is set, and a key the config lacks on the way is added (a
// plugin's `params`, `tracker.scan_timing`), so a value left at its default
// can be set. The result is validated as any config: a misspelt key is the
// strict reader's error, with the keys allowed there.

#include <string>
#include <utility>
#include <vector>

namespace infosched {

struct ConfigOverride {
  std::string path;   // e.g. policies[S2].reward.params.alpha
  std::string value;  // YAML: 0.3, true, aoa, [1, 2]
};

// "key.path=v1,v2,..." -> the path and its values (commas inside [...] or
// {...} do not split). Throws ParameterError naming the option if it has no '=', an empty
// path or an empty value.
std::pair<std::string, std::vector<std::string>> parse_sweep_option(const std::string& text);

// `yaml` (the text of a config called `name` in messages) with every override
// applied, as YAML text. Throws ParameterError naming the override and what
// the config has where its path breaks off (keys of the mapping, names of the
// list's elements). With `base_directory`, the config's relative file paths
// (plugin_paths, trajectory_file, plugin libraries given by path) are made
// absolute against it, so the result reads the same files wherever it is
// written.
std::string apply_overrides(const std::string& yaml, const std::string& name,
                            const std::vector<ConfigOverride>& overrides, const std::string& base_directory = "");

// Every combination of the swept values, the first option varying slowest.
std::vector<std::vector<ConfigOverride>> sweep_points(
    const std::vector<std::pair<std::string, std::vector<std::string>>>& options);

}  // namespace infosched
