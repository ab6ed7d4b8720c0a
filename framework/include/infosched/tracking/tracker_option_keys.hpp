#pragma once
// Every tracker option a config can set (the `tracker:` block), declared
// once: section, name, type, unit, range and doc, bound to its field of
// TrackerOptions, whose default it takes (util/option_keys.hpp). The config
// reader, TrackerOptions::validate and docs/config.md's table come from here.

#include <vector>

#include "infosched/tracking/tracker_options.hpp"
#include "infosched/parameters/option_keys.hpp"

namespace infosched {

// In the order of docs/config.md; sections "", "birth", "split", "belief",
// "undetected", "unscented".
const std::vector<OptionKey<TrackerOptions>>& tracker_option_keys();

}  // namespace infosched
