#pragma once
// Small search implementations the broken test plugins share.
#include "infosched/plugin/manifest.hpp"
#include "infosched/search/action_search.hpp"

namespace test_plugins {

class FirstActionSearch : public infosched::ActionSearch {
 public:
  explicit FirstActionSearch(const infosched::ParameterSet&,
                             infosched::SearchCapabilities capabilities = {.optimises = false})
      : ActionSearch(capabilities) {}
  infosched::SearchResult search(const infosched::Objective&, const infosched::ActionSpace& space,
                                 std::span<const infosched::PlatformAction>,
                                 infosched::RandomGenerator&) const override {
    infosched::SearchResult r;
    for (const auto& p : space.platforms()) r.action.push_back(p.action(0));
    return r;
  }
};

}  // namespace test_plugins
