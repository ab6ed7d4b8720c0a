#include "infosched/tracking/ray_bearing_update.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/math/spd.hpp"

namespace infosched {

namespace {

// Probabilists' Gauss-Hermite rule: E[f(xi)], xi ~ N(0, 1), as sum w_k f(x_k).
// The nodes are the eigenvalues of the Jacobi matrix (Golub-Welsch); the
// weights are 1 / (n psi_{n-1}(x_k)^2), psi the orthonormal Hermite
// polynomials, not the eigenvectors' squared first components: those carry
// an absolute error of about 1e-16 even where the weight is 1e-40, and
// the rays' importance ratios, large on the outer nodes, would multiply it.
struct HermiteRule {
  Eigen::VectorXd nodes, weights;
};

HermiteRule computed_hermite_rule(int n) {
  Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(n, n);
  for (int k = 1; k < n; ++k) jacobi(k, k - 1) = jacobi(k - 1, k) = std::sqrt(static_cast<double>(k));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(jacobi, Eigen::EigenvaluesOnly);
  HermiteRule rule{eigen.eigenvalues(), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    const double x = rule.nodes[i];
    double previous = 0.0, psi = 1.0;  // psi_{k-1}, psi_k
    for (int k = 0; k + 1 < n; ++k) {
      const double next = (x * psi - std::sqrt(static_cast<double>(k)) * previous) / std::sqrt(k + 1.0);
      previous = psi;
      psi = next;
    }
    rule.weights[i] = 1.0 / (n * psi * psi);
  }
  rule.weights /= rule.weights.sum();
  return rule;
}

// The rule for n nodes, computed once per thread: its eigen-decomposition
// costs many times the rest of the update (bench: BM_RayBearingUpdate).
const HermiteRule& hermite_rule(int n) {
  thread_local std::unordered_map<int, HermiteRule> rules;
  auto found = rules.find(n);
  if (found == rules.end()) found = rules.emplace(n, computed_hermite_rule(n)).first;
  return found->second;
}

// Along a ray: integrals over r > 0 of r^k N(r; mu, tau^2), k = 1, 2, 3,
// each divided by tau^k (so they depend on alpha = mu / tau alone) — with
// Phi and phi the standard normal CDF and density at alpha:
//   k = 1: alpha Phi + phi;  k = 2: (alpha^2 + 1) Phi + alpha phi;
//   k = 3: (alpha^3 + 3 alpha) Phi + (alpha^2 + 2) phi.
// For alpha << 0 these cancel; there the ray points away from the prior's
// mass, and the asymptotic forms of Mills' ratio keep their logs finite.
struct RayMoments {
  double log_m1;        // log of the k = 1 integral
  double m2_over_m1;    // ratio of the k = 2 and k = 1 integrals
  double m3_over_m1;
};

RayMoments ray_moments(double alpha) {
  const double log_phi = -0.5 * alpha * alpha - 0.5 * std::log(2.0 * kPi);
  if (alpha > -12.0) {
    const double phi = std::exp(log_phi);
    const double cdf = 0.5 * std::erfc(-alpha / std::sqrt(2.0));
    const double m1 = alpha * cdf + phi;
    const double m2 = (alpha * alpha + 1.0) * cdf + alpha * phi;
    const double m3 = (alpha * alpha * alpha + 3.0 * alpha) * cdf + (alpha * alpha + 2.0) * phi;
    return {std::log(m1), m2 / m1, m3 / m1};
  }
  // Phi(a) = phi / |a| (1 - 1/a^2 + 3/a^4 - 15/a^6 + 105/a^8 ...) gives
  // m1 = phi / a^2 (1 - 3/a^2 + 15/a^4 - 105/a^6), m2 = 2 phi / |a|^3 (1 - 6/a^2),
  // m3 = 6 phi / a^4 (1 - 10/a^2): below a = -12 the next terms are under 4e-5.
  const double a2 = alpha * alpha;
  const double m1 = (1.0 - 3.0 / a2 + 15.0 / (a2 * a2) - 105.0 / (a2 * a2 * a2)) / a2;
  const double m2 = 2.0 * (1.0 - 6.0 / a2) / (a2 * std::abs(alpha));
  const double m3 = 6.0 * (1.0 - 10.0 / a2) / (a2 * a2);
  return {log_phi + std::log(m1), m2 / m1, m3 / m1};
}

// The information (1 / variance) of the prior's angle about the receiver,
// linearised at its mean d from the receiver: where the search for the
// posterior's angle starts. Its variance is widened by the spread along the
// ray: nearer parts of the prior subtend wider angles.
double prior_angle_information(const Matrix2& p_pp, const Vector2& d) {
  const double range2 = d.squaredNorm();
  const Vector2 across(-d.y(), d.x());
  const double across_variance = across.dot(p_pp * across);
  if (!(range2 > 0.0) || !(across_variance > 0.0)) return 0.0;  // the receiver at the mean
  const double along_variance = d.dot(p_pp * d) / range2;
  return 1.0 / (across_variance / (range2 * range2) * (1.0 + 4.0 * along_variance / range2));
}

// The prior along the ray s + r u at angle theta from the receiver s:
// exp(-(a r^2 - 2 b r + c) / 2) / (2 pi sqrt|P|), a Gaussian in r of mean
// mu = b / a and std tau = 1 / sqrt(a). log_mass is the log of its integral
// over r > 0 with the polar Jacobian r: a density over theta.
struct Ray {
  Vector2 direction;
  double tau;
  RayMoments along;
  double log_mass;
};

struct PositionPrior {
  Matrix2 information;
  Vector2 offset;  // the prior's mean from the receiver
  double c;        // offset' information offset
  double log_det;
};

Ray ray_at(double theta, const PositionPrior& prior) {
  Ray ray;
  ray.direction = Vector2(std::cos(theta), std::sin(theta));
  const double a = ray.direction.dot(prior.information * ray.direction);
  const double b = ray.direction.dot(prior.information * prior.offset);
  const double mu = b / a;
  ray.tau = 1.0 / std::sqrt(a);
  ray.along = ray_moments(mu / ray.tau);
  // The Gaussian's constant, exp(-(c - b^2/a) / 2), sqrt(2 pi) tau from the
  // r-Gaussian, and tau m1 from the Jacobian.
  ray.log_mass = -std::log(2.0 * kPi) - 0.5 * prior.log_det - 0.5 * (prior.c - b * mu) + 0.5 * std::log(2.0 * kPi) +
                 2.0 * std::log(ray.tau) + ray.along.log_m1;
  return ray;
}

// Where the rays go: a Gaussian N(centre, spread^2) fitted at the mode of
// the posterior over the ray's angle (the bearing's likelihood times the
// prior's mass along each ray), the spread from its curvature there. The
// search is Newton's on central differences from `start`, each step uphill
// (halved until it is) and at most a few spreads long, so a bearing far out
// in the prior's angle, as after a manoeuvre, still finds the posterior: a
// proposal that stays on the likelihood steps over a prior narrower than the
// bearing's noise, and one that stays on the prior's linearised angle loses
// the posterior where the receiver is inside the spread.
struct AngleProposal {
  double centre, spread, log_density;
};

template <class LogDensity>
AngleProposal fitted_angle_proposal(const LogDensity& log_density, double start, double start_spread) {
  double theta = start, spread = start_spread, f = log_density(theta);
  for (int iteration = 0; iteration < 40; ++iteration) {
    const double h = 0.1 * spread;
    const double ahead = log_density(theta + h), behind = log_density(theta - h);
    const double slope = (ahead - behind) / (2.0 * h);
    const double curvature = (ahead - 2.0 * f + behind) / (h * h);
    double step;
    if (curvature < 0.0) {
      spread = 1.0 / std::sqrt(-curvature);
      step = std::clamp(-slope / curvature, -4.0 * spread, 4.0 * spread);
    } else {
      step = slope > 0.0 ? spread : -spread;  // not concave here: walk uphill a spread
    }
    // Near enough: the weights correct a proposal a little off the mode.
    if (curvature < 0.0 && std::abs(step) < 0.1 * spread) break;
    double next = theta + step, at_next = log_density(next);
    for (int halving = 0; !(at_next >= f) && halving < 30; ++halving) {
      step *= 0.5;
      next = theta + step;
      at_next = log_density(next);
    }
    if (!(at_next >= f)) break;
    theta = next;
    f = at_next;
  }
  return {theta, spread, f};
}

Matrix2 position_block(const StateMatrix& p) {
  Matrix2 out;
  out << p(kX, kX), p(kX, kY), p(kY, kX), p(kY, kY);
  return out;
}

}  // namespace

double ray_update_reach(const RayUpdateOptions& options, double noise_std_rad) {
  if (!(options.curvature_at_least > 0.0)) return options.receiver_within_std;
  return std::min(options.receiver_within_std, 1.0 / std::sqrt(options.curvature_at_least * noise_std_rad));
}

bool holds_receiver(const GaussianComponent& c, const Vector2& receiver, double within_std) {
  const Eigen::LLT<Matrix2> llt(position_block(c.covariance));
  if (llt.info() != Eigen::Success) return false;
  const Vector2 d = position_of(c.mean) - receiver;
  return d.dot(llt.solve(d)) <= within_std * within_std;
}

namespace {

// The Gaussian the rays sit on: fitted at the mode of the exact posterior
// over the ray's angle, searched from the product of the likelihood and the
// prior's linearised angle, and again from the bearing if that is likelier.
AngleProposal angle_proposal(const PositionPrior& position, const Matrix2& p_pp, double bearing, double sigma_rad) {
  // The posterior over the ray's angle, up to p(z)'s constant: the
  // likelihood N(theta; z, sigma^2) over angles unwrapped about z, times the
  // prior's mass along the ray.
  const auto log_density = [&](double theta) {
    const double off = (theta - bearing) / sigma_rad;
    return -0.5 * off * off - std::log(std::sqrt(2.0 * kPi) * sigma_rad) + ray_at(theta, position).log_mass;
  };
  const Vector2& d = position.offset;
  const double prior_angle = bearing + wrap_angle(std::atan2(d.y(), d.x()) - bearing);
  const double likelihood_information = 1.0 / (sigma_rad * sigma_rad);
  const double angle_information = prior_angle_information(p_pp, d);
  const double start_spread = 1.0 / std::sqrt(likelihood_information + angle_information);
  const double start =
      start_spread * start_spread * (likelihood_information * bearing + angle_information * prior_angle);
  AngleProposal proposal = fitted_angle_proposal(log_density, start, start_spread);
  if (log_density(bearing) > proposal.log_density) {
    const AngleProposal from_bearing = fitted_angle_proposal(log_density, bearing, sigma_rad);
    if (from_bearing.log_density > proposal.log_density) proposal = from_bearing;
  }
  return proposal;
}

// The posterior of the position, relative to the receiver, and log p(z).
struct PositionPosterior {
  Vector2 mean_from_receiver;
  Matrix2 covariance;
  double log_likelihood = 0.0;
};

// Each ray a Gauss-Hermite node of the proposal, weighted by the posterior's
// density over the proposal's.
PositionPosterior along_the_rays(const PositionPrior& position, const AngleProposal& proposal, double bearing,
                                 double sigma_rad, int nodes) {
  const HermiteRule& rule = hermite_rule(nodes);
  std::vector<double> log_weight(static_cast<std::size_t>(nodes));
  std::vector<Ray> rays(static_cast<std::size_t>(nodes));
  double largest = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < nodes; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const double xi = rule.nodes[k];
    const double theta = proposal.centre + proposal.spread * xi;
    rays[i] = ray_at(theta, position);
    const double off = (theta - bearing) / sigma_rad;
    const double log_over_proposal = -0.5 * off * off + 0.5 * xi * xi + std::log(proposal.spread / sigma_rad);
    log_weight[i] = std::log(rule.weights[k]) + log_over_proposal + rays[i].log_mass;
    largest = std::max(largest, log_weight[i]);
  }
  if (!std::isfinite(largest)) throw NumericalError("ray bearing update: no ray carries prior mass");
  double total = 0.0;
  for (const double w : log_weight) total += std::exp(w - largest);
  Vector2 mean_r = Vector2::Zero();
  Matrix2 second = Matrix2::Zero();  // about the receiver
  for (int k = 0; k < nodes; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const double w = std::exp(log_weight[i] - largest) / total;
    if (w == 0.0) continue;
    const Ray& ray = rays[i];
    mean_r += w * ray.tau * ray.along.m2_over_m1 * ray.direction;
    second += w * ray.tau * ray.tau * ray.along.m3_over_m1 * ray.direction * ray.direction.transpose();
  }
  // p(z): the rays' prior mass (a density over the bearing), averaged over
  // the likelihood's nodes.
  return {mean_r, symmetrised(Matrix2(second - mean_r * mean_r.transpose())), largest + std::log(total)};
}

// The whole state's posterior from the position's: x_v | x_p ~
// N(m_v + G (x_p - m_p), P_vv - G P_pv).
GaussianComponent with_velocity(const GaussianComponent& prior, const PositionPrior& position,
                                const Vector2& mean_post_p, const Matrix2& sigma_pp) {
  const Vector2 mean_p = position_of(prior.mean);
  Matrix2 p_vp, p_vv;
  p_vp << prior.covariance(kVx, kX), prior.covariance(kVx, kY), prior.covariance(kVy, kX), prior.covariance(kVy, kY);
  p_vv << prior.covariance(kVx, kVx), prior.covariance(kVx, kVy), prior.covariance(kVy, kVx),
      prior.covariance(kVy, kVy);
  const Matrix2 gain = p_vp * position.information;
  const Vector2 mean_post_v = velocity_of(prior.mean) + gain * (mean_post_p - mean_p);
  const Matrix2 sigma_vv = symmetrised(Matrix2(p_vv - gain * p_vp.transpose() + gain * sigma_pp * gain.transpose()));
  const Matrix2 sigma_vp = gain * sigma_pp;
  GaussianComponent out;
  out.weight = prior.weight;
  out.mean << mean_post_p.x(), mean_post_v.x(), mean_post_p.y(), mean_post_v.y();
  const int pos[2] = {kX, kY}, vel[2] = {kVx, kVy};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      out.covariance(pos[i], pos[j]) = sigma_pp(i, j);
      out.covariance(vel[i], vel[j]) = sigma_vv(i, j);
      out.covariance(vel[i], pos[j]) = out.covariance(pos[j], vel[i]) = sigma_vp(i, j);
    }
  }
  return out;
}

}  // namespace

UkfUpdate ray_bearing_update(const GaussianComponent& prior, double bearing, double sigma_rad,
                             const Vector2& receiver, int nodes) {
  if (nodes < 2) throw ParameterError("ray bearing update: nodes must be >= 2, got " + std::to_string(nodes));
  if (!(sigma_rad > 0.0) || !std::isfinite(bearing)) {
    throw ParameterError("ray bearing update: the bearing must be finite and its std positive");
  }
  const Vector2 mean_p = position_of(prior.mean);
  const Matrix2 p_pp = position_block(prior.covariance);
  const auto llt = checked_cholesky(p_pp, "position covariance");
  PositionPrior position;
  position.information = llt.solve(Matrix2::Identity());
  position.log_det = 2.0 * std::log(llt.matrixL()(0, 0) * llt.matrixL()(1, 1));
  position.offset = mean_p - receiver;
  position.c = position.offset.dot(position.information * position.offset);

  const AngleProposal proposal = angle_proposal(position, p_pp, bearing, sigma_rad);
  const PositionPosterior posterior = along_the_rays(position, proposal, bearing, sigma_rad, nodes);
  UkfUpdate out;
  out.posterior = with_velocity(prior, position, receiver + posterior.mean_from_receiver, posterior.covariance);
  out.log_likelihood = posterior.log_likelihood;
  if (!out.posterior.mean.allFinite() || !out.posterior.covariance.allFinite()) {
    throw NumericalError("ray bearing update produced a non-finite posterior");
  }
  return out;
}

}  // namespace infosched
