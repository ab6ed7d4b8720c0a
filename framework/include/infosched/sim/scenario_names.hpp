#pragma once
// A scenario's platforms, sensors and targets by the names a measurement log
// or a live stream gives them, and how far from the config's position a
// static or scripted platform may be reported (the rounding of printed
// digits).

#include <algorithm>
#include <string>
#include <vector>

#include "infosched/math/types.hpp"
#include "infosched/util/suggest.hpp"

namespace infosched {

// The index of the item named `name`, or -1.
template <typename Named>
int index_by_name(const std::vector<Named>& items, const std::string& name) {
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}

// "a, b, c": the names, for an error that lists what is allowed.
template <typename Named>
std::string names_of(const std::vector<Named>& items) {
  std::vector<std::string> names;
  for (const auto& item : items) names.push_back(item.name);
  return join(names);
}

inline double position_tolerance_m(const Vector2& p) { return std::max(1e-3, 1e-9 * p.norm()); }

}  // namespace infosched
