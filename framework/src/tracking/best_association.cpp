#include "infosched/tracking/best_association.hpp"

#include <algorithm>
#include <functional>

namespace infosched {

AssociationProbe::AssociationProbe(const MultiBernoulliMixtureTracker& before) {
  for (const auto& h : before.hypotheses()) {
    for (const auto& t : h.tracks) {
      held_.push_back(t);
      first_new_id_ = std::max(first_new_id_, t->id + 1);
    }
  }
  // Hypotheses share most of their tracks: each once.
  std::sort(held_.begin(), held_.end(), std::less<>{});
  held_.erase(std::unique(held_.begin(), held_.end()), held_.end());
}

BestAssociation AssociationProbe::after(const MultiBernoulliMixtureTracker& tracker, double time_s) const {
  BestAssociation out;
  if (tracker.hypotheses().empty()) return out;
  // Hypotheses are kept sorted by weight, the most probable first.
  for (const auto& t : tracker.hypotheses().front().tracks) {
    if (t->last_update_s != time_s || std::binary_search(held_.begin(), held_.end(), t, std::less<>{})) continue;
    if (t->id >= first_new_id_) {
      out.started = t->id;
    } else {
      out.track = t->id;
    }
  }
  return out;
}

}  // namespace infosched
