// Ghosts by hand: three emitters heard by three bearing receivers. Where two
// receivers' bearings of different emitters cross there is a ghost that
// those two cannot rule out; the third receiver's bearings and the beams'
// times can. With the many-target settings (births weighed by the targets
// not yet found, tracks tentative until their beam is fitted) no track is
// confirmed away from an emitter: neither a young track's open range nor a
// crossing of two emitters' bearings, which fits no beam. (With the default
// settings a young track is confirmed at its first bearing.) The report ends
// with the three emitters, each within its own spread.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

#include "infosched/conformance/load_plugin.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"

namespace infosched {
namespace {

struct Emitter {
  Vector2 position;
  double period_s, phase_rad;
};
const std::vector<Emitter> kEmitters = {{{0, 0}, 2.0, 0.3}, {{1500, 300}, 2.5, 1.7}, {{700, 1200}, 3.0, 4.0}};
const std::vector<Vector2> kReceivers = {{-2000, -2000}, {3000, -1500}, {500, 3500}};

// Every pulse before `until_s` of each beam at each receiver, as noise-free
// bearings in time order: emitter i is heard at receiver j when its beam
// points at j.
std::vector<Measurement> pulses(double until_s) {
  std::vector<Measurement> out;
  for (const Emitter& e : kEmitters) {
    const double rate = 2.0 * kPi / e.period_s;
    for (std::size_t j = 0; j < kReceivers.size(); ++j) {
      const Vector2 to_receiver = kReceivers[j] - e.position;
      const double direction = std::atan2(to_receiver.y(), to_receiver.x());
      const double first_s = std::fmod(direction - e.phase_rad + 4.0 * kPi, 2.0 * kPi) / rate;
      for (double t = first_s; t < until_s; t += e.period_s) {
        Measurement m;
        m.time_s = t;
        m.platform = static_cast<int>(j);
        m.pose.position = kReceivers[j];
        m.pose.time_s = m.time_s;
        m.value = MeasurementVector::Constant(1, wrap_angle(direction + kPi));
        out.push_back(m);
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const Measurement& a, const Measurement& b) { return a.time_s < b.time_s; });
  return out;
}

double distance_to_nearest_emitter(const Vector2& p) {
  double best = 1e300;
  for (const Emitter& e : kEmitters) best = std::min(best, (p - e.position).norm());
  return best;
}

TEST(Ghosts, NoTrackIsConfirmedAwayFromAnEmitterAndTheReportEndsWithTheThree) {
  const auto aoa = conformance::load_sensor_plugin(
      std::filesystem::path(INFOSCHED_BUILTIN_PLUGIN_DIR) / "infosched_sensor_aoa.so", "aoa");
  TrackerOptions o;
  o.model.pulse_rate_hz = 1.0 / 2.5;
  o.model.process_noise_q = 0.01;
  o.model.birth_rate_hz = 0.002;
  o.model.birth.max_range_m = 8000;
  o.undetected.x_min_m = -1000;
  o.undetected.x_max_m = 2500;
  o.undetected.y_min_m = -1000;
  o.undetected.y_max_m = 2500;
  o.undetected.cell_m = 500;
  o.undetected.expected_targets = 5;
  o.undetected.births = true;
  o.association.tentative_until_beam = true;
  MultiBernoulliMixtureTracker tracker(o);
  for (const Measurement& m : pulses(20.0)) {
    tracker.update(m, *aoa, 0.0);
    for (const TrackPtr& t : tracker.hypotheses().front().tracks) {
      if (!t->confirmed) continue;
      const StateVector mean = t->density.mean();
      EXPECT_LT(distance_to_nearest_emitter(Vector2(mean[kX], mean[kY])), 150.0)
          << "a confirmed ghost: track " << t->id << " at " << m.time_s << " s";
    }
  }
  const std::vector<TrackEstimate> report = tracker.estimates(20.0);
  ASSERT_EQ(report.size(), kEmitters.size());
  // Each report is one emitter, within its own spread: the position's
  // squared Mahalanobis distance below chi-square(2)'s 99.9% point.
  for (const TrackEstimate& e : report) {
    double nees = 1e300;
    for (const Emitter& emitter : kEmitters) {
      const Vector2 error = Vector2(e.mean[kX], e.mean[kY]) - emitter.position;
      Matrix2 p;
      p << e.covariance(kX, kX), e.covariance(kX, kY), e.covariance(kY, kX), e.covariance(kY, kY);
      nees = std::min(nees, error.dot(p.ldlt().solve(error)));
    }
    EXPECT_LT(nees, 13.8) << "track " << e.id;
  }
}

}  // namespace
}  // namespace infosched
