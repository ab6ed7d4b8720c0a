#include "infosched/io/associations_csv.hpp"

#include <sstream>

namespace infosched {

namespace {

void write_id(std::ostream& s, const std::optional<int>& id) {
  s << ',';
  if (id) s << *id;
}

}  // namespace

std::string associations_csv(const std::vector<AssociationRecord>& records, const Scenario& scenario) {
  std::ostringstream s;
  s.precision(17);
  s << "realisation,time_s,receiver,sensor,origin,track,started,hypothesis_probability,hypotheses\n";
  for (const auto& r : records) {
    const Measurement& m = r.measurement;
    const PlatformSpec& platform = scenario.platforms.at(static_cast<std::size_t>(m.platform));
    s << r.realisation << ',' << m.time_s << ',' << platform.name << ','
      << platform.sensors.at(static_cast<std::size_t>(m.sensor)).name << ',';
    if (m.origin >= 0) s << scenario.targets.at(static_cast<std::size_t>(m.origin)).name;
    write_id(s, r.association.track);
    write_id(s, r.association.started);
    s << ',' << r.hypothesis_probability << ',' << r.hypotheses << '\n';
  }
  return s.str();
}

}  // namespace infosched
