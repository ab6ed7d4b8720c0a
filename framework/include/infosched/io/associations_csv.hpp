#pragma once
// associations.csv of `infosched track --associations`: one row per
// measurement of the log, in order, with what the most probable hypothesis
// made of it just after the update (tracking/best_association.hpp):
//   realisation,time_s,receiver,sensor,origin,track,started,hypothesis_probability,hypotheses
// origin: the log's truth, a target's name, or empty for a false alarm (or a
// log without truth); track: the existing track that took it; started: the
// track it started; both empty: a false alarm in that hypothesis;
// hypothesis_probability: that hypothesis' probability; hypotheses: how
// many the tracker holds.

#include <string>
#include <vector>

#include "infosched/sensing/measurement.hpp"
#include "infosched/sim/scenario.hpp"
#include "infosched/tracking/best_association.hpp"

namespace infosched {

struct AssociationRecord {
  std::size_t realisation = 0;
  Measurement measurement;
  BestAssociation association;
  double hypothesis_probability = 0.0;
  std::size_t hypotheses = 0;
};

std::string associations_csv(const std::vector<AssociationRecord>& records, const Scenario& scenario);

}  // namespace infosched
