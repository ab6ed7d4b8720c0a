#include "infosched/tracking/ray_bearing_update.hpp"

#include <Eigen/Eigenvalues>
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
// cost 9 times the rest of the update with 16 nodes, 60 times with 64
// (bench: BM_RayBearingUpdate).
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
// linearised at its mean d from the receiver, for placing the rays. Its
// variance is widened by the spread along the ray: nearer parts of the
// prior subtend wider angles, and a proposal narrower than the posterior
// loses its tails. It fades to 0 (the likelihood's own nodes) as the bearing
// leaves the prior's angle (`offset` from it), where the linearisation no
// longer says where the posterior is (a bearing pointing away from the
// prior reaches it only through its tail behind the receiver).
double prior_angle_information(const Matrix2& p_pp, const Vector2& d, double sigma_rad, double offset) {
  const double range2 = d.squaredNorm();
  const Vector2 across(-d.y(), d.x());
  const double across_variance = across.dot(p_pp * across);
  if (!(range2 > 0.0) || !(across_variance > 0.0)) return 0.0;  // the receiver at the mean
  const double along_variance = d.dot(p_pp * d) / range2;
  const double angle_variance = across_variance / (range2 * range2) * (1.0 + 4.0 * along_variance / range2);
  const double mismatch = std::abs(offset) / std::sqrt(sigma_rad * sigma_rad + angle_variance);
  const double fade = mismatch <= 3.0 ? 1.0 : mismatch >= 6.0 ? 0.0 : 0.5 * (1.0 + std::cos(kPi * (mismatch - 3.0) / 3.0));
  return fade / angle_variance;
}

Matrix2 position_block(const StateMatrix& p) {
  Matrix2 out;
  out << p(kX, kX), p(kX, kY), p(kY, kX), p(kY, kY);
  return out;
}

}  // namespace

bool holds_receiver(const GaussianComponent& c, const Vector2& receiver, double within_std) {
  const Eigen::LLT<Matrix2> llt(position_block(c.covariance));
  if (llt.info() != Eigen::Success) return false;
  const Vector2 d = position_of(c.mean) - receiver;
  return d.dot(llt.solve(d)) <= within_std * within_std;
}

UkfUpdate ray_bearing_update(const GaussianComponent& prior, double bearing, double sigma_rad,
                             const Vector2& receiver, int nodes) {
  if (nodes < 2) throw ParameterError("ray bearing update: nodes must be >= 2, got " + std::to_string(nodes));
  if (!(sigma_rad > 0.0) || !std::isfinite(bearing)) {
    throw ParameterError("ray bearing update: the bearing must be finite and its std positive");
  }
  const Vector2 mean_p = position_of(prior.mean);
  const Matrix2 p_pp = position_block(prior.covariance);
  const auto llt = checked_cholesky(p_pp, "position covariance");
  const Matrix2 information = llt.solve(Matrix2::Identity());
  const double log_det = 2.0 * std::log(llt.matrixL()(0, 0) * llt.matrixL()(1, 1));
  const Vector2 d = mean_p - receiver;
  const double c = d.dot(information * d);

  // The rays are placed where the posterior over their angle lies: the
  // Gauss-Hermite nodes of N(theta; centre, spread^2), the product of the
  // bearing's likelihood and the prior's angle seen from the receiver
  // (linearised), each node weighted by likelihood x prior mass / proposal.
  // Where the receiver is inside the spread the prior's angle is wide, the
  // product is the likelihood and the weights are the prior masses. Where
  // the prior is narrow across the ray (many across-ray stds from the
  // receiver) the likelihood's own nodes would step over it.
  const double centre_angle = bearing + wrap_angle(std::atan2(d.y(), d.x()) - bearing);
  const double likelihood_information = 1.0 / (sigma_rad * sigma_rad);
  const double angle_information = prior_angle_information(p_pp, d, sigma_rad, centre_angle - bearing);
  const double spread = 1.0 / std::sqrt(likelihood_information + angle_information);
  const double centre = spread * spread * (likelihood_information * bearing + angle_information * centre_angle);

  const HermiteRule& rule = hermite_rule(nodes);
  std::vector<double> log_weight(static_cast<std::size_t>(nodes));
  std::vector<Vector2> direction(static_cast<std::size_t>(nodes));
  std::vector<RayMoments> along(static_cast<std::size_t>(nodes));
  std::vector<double> tau(static_cast<std::size_t>(nodes));
  double largest = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < nodes; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const double theta = centre + spread * rule.nodes[k];
    const Vector2 u(std::cos(theta), std::sin(theta));
    // The prior along the ray s + r u: exp(-(a r^2 - 2 b r + c) / 2) / (2 pi sqrt|P|).
    const double a = u.dot(information * u), b = u.dot(information * d);
    const double mu = b / a;
    tau[i] = 1.0 / std::sqrt(a);
    along[i] = ray_moments(mu / tau[i]);
    direction[i] = u;
    // log likelihood(theta) / proposal(theta); 0 where the proposal is the likelihood.
    const double off = (theta - bearing) / sigma_rad;
    const double log_ratio = -0.5 * off * off + 0.5 * rule.nodes[k] * rule.nodes[k] + std::log(spread / sigma_rad);
    // Prior mass along the ray with its Jacobian r: the Gaussian's constant,
    // exp(-(c - b^2/a) / 2), sqrt(2 pi) tau from the r-Gaussian, and tau m1.
    log_weight[i] = std::log(rule.weights[k]) + log_ratio - std::log(2.0 * kPi) - 0.5 * log_det -
                    0.5 * (c - b * mu) + 0.5 * std::log(2.0 * kPi) + 2.0 * std::log(tau[i]) + along[i].log_m1;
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
    mean_r += w * tau[i] * along[i].m2_over_m1 * direction[i];
    second += w * tau[i] * tau[i] * along[i].m3_over_m1 * direction[i] * direction[i].transpose();
  }
  const Matrix2 sigma_pp = symmetrised(Matrix2(second - mean_r * mean_r.transpose()));
  const Vector2 mean_post_p = receiver + mean_r;

  // Velocity from position: x_v | x_p ~ N(m_v + G (x_p - m_p), P_vv - G P_pv).
  Matrix2 p_vp, p_vv;
  p_vp << prior.covariance(kVx, kX), prior.covariance(kVx, kY), prior.covariance(kVy, kX), prior.covariance(kVy, kY);
  p_vv << prior.covariance(kVx, kVx), prior.covariance(kVx, kVy), prior.covariance(kVy, kVx),
      prior.covariance(kVy, kVy);
  const Matrix2 gain = p_vp * information;
  const Vector2 mean_post_v = velocity_of(prior.mean) + gain * (mean_post_p - mean_p);
  const Matrix2 sigma_vv = symmetrised(Matrix2(p_vv - gain * p_vp.transpose() + gain * sigma_pp * gain.transpose()));
  const Matrix2 sigma_vp = gain * sigma_pp;

  UkfUpdate out;
  out.posterior.weight = prior.weight;
  out.posterior.mean << mean_post_p.x(), mean_post_v.x(), mean_post_p.y(), mean_post_v.y();
  const int pos[2] = {kX, kY}, vel[2] = {kVx, kVy};
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) {
      out.posterior.covariance(pos[i], pos[j]) = sigma_pp(i, j);
      out.posterior.covariance(vel[i], vel[j]) = sigma_vv(i, j);
      out.posterior.covariance(vel[i], pos[j]) = out.posterior.covariance(pos[j], vel[i]) = sigma_vp(i, j);
    }
  }
  // p(z): the rays' prior mass (a density over the bearing), averaged over
  // the likelihood's nodes.
  out.log_likelihood = largest + std::log(total);
  if (!out.posterior.mean.allFinite() || !out.posterior.covariance.allFinite()) {
    throw NumericalError("ray bearing update produced a non-finite posterior");
  }
  return out;
}

}  // namespace infosched
