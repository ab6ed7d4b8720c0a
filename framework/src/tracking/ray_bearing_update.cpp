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

// Probabilists' Gauss-Hermite rule: E[f(xi)], xi ~ N(0, 1), as sum w_k f(x_k)
// (Golub-Welsch: the nodes are the eigenvalues of the Jacobi matrix).
struct HermiteRule {
  Eigen::VectorXd nodes, weights;
};

HermiteRule computed_hermite_rule(int n) {
  Eigen::MatrixXd jacobi = Eigen::MatrixXd::Zero(n, n);
  for (int k = 1; k < n; ++k) jacobi(k, k - 1) = jacobi(k - 1, k) = std::sqrt(static_cast<double>(k));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(jacobi);
  return {eigen.eigenvalues(), eigen.eigenvectors().row(0).transpose().array().square()};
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
  const auto llt = checked_cholesky(position_block(prior.covariance), "position covariance");
  const Matrix2 information = llt.solve(Matrix2::Identity());
  const double log_det = 2.0 * std::log(llt.matrixL()(0, 0) * llt.matrixL()(1, 1));
  const Vector2 d = mean_p - receiver;
  const double c = d.dot(information * d);

  const HermiteRule& rule = hermite_rule(nodes);
  std::vector<double> log_weight(static_cast<std::size_t>(nodes));
  std::vector<Vector2> direction(static_cast<std::size_t>(nodes));
  std::vector<RayMoments> along(static_cast<std::size_t>(nodes));
  std::vector<double> tau(static_cast<std::size_t>(nodes));
  double largest = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < nodes; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const double theta = bearing + sigma_rad * rule.nodes[k];
    const Vector2 u(std::cos(theta), std::sin(theta));
    // The prior along the ray s + r u: exp(-(a r^2 - 2 b r + c) / 2) / (2 pi sqrt|P|).
    const double a = u.dot(information * u), b = u.dot(information * d);
    const double mu = b / a;
    tau[i] = 1.0 / std::sqrt(a);
    along[i] = ray_moments(mu / tau[i]);
    direction[i] = u;
    // Prior mass along the ray with its Jacobian r: the Gaussian's constant,
    // exp(-(c - b^2/a) / 2), sqrt(2 pi) tau from the r-Gaussian, and tau m1.
    log_weight[i] = std::log(rule.weights[k]) - std::log(2.0 * kPi) - 0.5 * log_det - 0.5 * (c - b * mu) +
                    0.5 * std::log(2.0 * kPi) + 2.0 * std::log(tau[i]) + along[i].log_m1;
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
