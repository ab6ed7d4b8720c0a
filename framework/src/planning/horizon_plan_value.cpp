// J of a plan and its gradient by reverse mode. The forward sweep keeps, per
// component, the covariance each update started from; the backward sweep
// takes dJ/dP from the last step to the first through the adjoint of each
// update (and of its gain) and each prediction, and collects what reaches
// the platforms' planned positions; the positions take it back to the
// parameters through the velocity squashing.

#include <cmath>

#include "infosched/reward/expected_divergence.hpp"
#include "planning/horizon_plan.hpp"

namespace infosched {

namespace {

using Small = MeasurementMatrix;

bool is_kl(const DivergenceForm& form) { return form.kind == DivergenceForm::Kind::kKullbackLeibler; }

// f of a 1-D measurement with psi = S / R. Renyi's trace term is written
// 1/2 (1 - 1/(1 + alpha psi)) here (expected_renyi's alpha psi / (2 (1 +
// alpha psi)) keeps more digits at small psi): the planner's values and
// choices stay those it has always made.
double scalar_divergence(const DivergenceForm& form, double psi) {
  if (is_kl(form)) return 0.5 * std::log1p(psi);
  const double alpha = form.alpha;
  return (std::log1p(alpha * psi) - alpha * std::log1p(psi)) / (2.0 * (1.0 - alpha)) +
         0.5 * (1.0 - 1.0 / (1.0 + alpha * psi));
}

// df/dpsi of scalar_divergence.
double scalar_divergence_slope(const DivergenceForm& form, double psi) {
  if (is_kl(form)) return 0.5 / (1.0 + psi);
  const double a = form.alpha;
  const double q = 1.0 + a * psi;
  return (a / q - a / (1.0 + psi)) / (2.0 * (1.0 - a)) + 0.5 * a / (q * q);
}

double det2(const Small& m) { return m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0); }

Small inverse2(const Small& m) {
  const double det = det2(m);
  Small out(2, 2);
  out << m(1, 1) / det, -m(0, 1) / det, -m(1, 0) / det, m(0, 0) / det;
  return out;
}

// f of a measurement with noise R and predicted measurement covariance S
// (d = 1 or 2), through the similarity-invariant forms of paper §III:
// |I + a Psi| = |R + a S| / |R|, tr (I + a Psi)^-1 = tr (R + a S)^-1 R.
double divergence(const DivergenceForm& form, const Small& r, const Small& s) {
  if (r.rows() == 1) return scalar_divergence(form, s(0, 0) / r(0, 0));
  const double det_r = det2(r);
  const Small full = r + s;
  if (is_kl(form)) return 0.5 * std::log(det2(full) / det_r);
  const double alpha = form.alpha;
  const Small partial = r + alpha * s;
  const double det_partial = det2(partial);
  // tr(adj(M) R) / |M| = tr(M^-1 R)
  const double trace = (partial(1, 1) * r(0, 0) - partial(0, 1) * r(1, 0) - partial(1, 0) * r(0, 1) +
                        partial(0, 0) * r(1, 1)) /
                       det_partial;
  return (std::log(det_partial / det_r) - alpha * std::log(det2(full) / det_r)) / (2.0 * (1.0 - alpha)) +
         0.5 * (2.0 - trace);
}

// dD/dR and dD/dS of divergence(), each scaled by `scale`.
void divergence_adjoint(const DivergenceForm& form, const Small& r, const Small& s, double scale, Small& d_r,
                        Small& d_s) {
  if (r.rows() == 1) {
    const double psi = s(0, 0) / r(0, 0);
    const double slope = scale * scalar_divergence_slope(form, psi);
    d_s = Small::Constant(1, 1, slope / r(0, 0));
    d_r = Small::Constant(1, 1, -slope * psi / r(0, 0));
    return;
  }
  // d log|M| = tr(M^-1 dM); d tr(M^-1 R) = tr(M^-1 dR) - tr(M^-1 dM M^-1 R).
  const Small full_inverse = inverse2(r + s);
  if (is_kl(form)) {
    d_s = 0.5 * scale * full_inverse;
    d_r = d_s - 0.5 * scale * inverse2(r);
    return;
  }
  const double alpha = form.alpha;
  const double c = 1.0 / (2.0 * (1.0 - alpha));
  const Small partial_inverse = inverse2(r + alpha * s);
  const Small d_partial = c * partial_inverse + 0.5 * partial_inverse * r * partial_inverse;
  const Small d_full = -c * alpha * full_inverse;
  d_r = scale * (d_partial + d_full - 0.5 * inverse2(r) - 0.5 * partial_inverse);
  d_s = scale * (alpha * d_partial + d_full);
}

void add_symmetric_outer(StateMatrix& m, double scale, const StateVector& a, const StateVector& b) {
  m.noalias() += (0.5 * scale) * (a * b.transpose() + b * a.transpose());
}

}  // namespace

HorizonPlan::Lifted HorizonPlan::lifted(const LinearisationAtPose& l, const Vector2& offset) const {
  return {l.jacobian + l.d_jacobian[0] * offset[0] + l.d_jacobian[1] * offset[1],
          l.noise + l.d_noise[0] * offset[0] + l.d_noise[1] * offset[1],
          l.detection + l.d_detection[0] * offset[0] + l.d_detection[1] * offset[1]};
}

double HorizonPlan::gain(const Lifted& m, const StateMatrix& p) const {
  const Small s = m.h * p * m.h.transpose();
  return m.pd * divergence(form_, m.r, s);
}

void HorizonPlan::update(const Lifted& m, StateMatrix& p) const {
  // P+ = P - P_D P H' (P_D S + R)^-1 H P: the Kalman update with R / P_D.
  const Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, 2> ph = p * m.h.transpose();
  const Small inn = m.pd * (m.h * ph) + m.r;
  const Small inverse = inn.rows() == 1 ? Small::Constant(1, 1, 1.0 / inn(0, 0)) : inverse2(inn);
  p -= m.pd * ph * inverse * ph.transpose();
}

void HorizonPlan::predict(StateMatrix& p) const {
  // State order [x, vx, y, vy]: F adds t times row v to row x and row vy to
  // row y. fp = F p, then p = fp F' + Q, on the upper triangle.
  const double t = transition_(kX, kVx);
  StateMatrix fp;
  for (int j = 0; j < 4; ++j) {
    fp(kX, j) = p(kX, j) + t * p(kVx, j);
    fp(kVx, j) = p(kVx, j);
    fp(kY, j) = p(kY, j) + t * p(kVy, j);
    fp(kVy, j) = p(kVy, j);
  }
  for (int i = 0; i < 4; ++i) {
    for (int j = i; j < 4; ++j) {
      double sum = process_noise_(i, j) + fp(i, j);
      if (j == kX) sum += fp(i, kVx) * t;
      if (j == kY) sum += fp(i, kVy) * t;
      p(i, j) = sum;
      p(j, i) = sum;
    }
  }
}

void HorizonPlan::predict_adjoint(StateMatrix& d_p) const {
  d_p = (transition_.transpose() * d_p * transition_).eval();
}

HorizonPlan::Positions HorizonPlan::positions(const double* parameters, bool with_gradient) const {
  const std::size_t platforms = context_.platforms.size();
  const auto steps = static_cast<std::size_t>(steps_);
  Positions out;
  out.at.resize(steps * platforms);
  out.offset.resize(steps * platforms);
  if (with_gradient) out.penalty_gradient.assign(steps * platforms, Vector2::Zero());
  const double d_min = context_.stand_off_m;
  std::vector<Vector2> running(platforms);
  for (std::size_t k = 0; k < platforms; ++k) running[k] = context_.platforms[k].now.position;
  for (std::size_t n = 0; n < steps; ++n) {
    for (std::size_t k = 0; k < platforms; ++k) {
      const std::size_t at_index = n * platforms + k;
      const PlatformAtDecision& platform = context_.platforms[k];
      const int index = planned_index_[k];
      if (index >= 0) {
        const std::size_t q = 2 * (n * planned_.size() + static_cast<std::size_t>(index));
        running[k] += context_.step_s * squashed_velocity(parameters[q], parameters[q + 1],
                                                          max_speed_[static_cast<std::size_t>(index)]);
        out.at[at_index] = running[k];
      } else if (platform.controlled) {
        running[k] += context_.step_s * fixed_velocity_[k];
        out.at[at_index] = running[k];
      } else {
        out.at[at_index] = platform.scripted_path[n].position;
      }
      const Vector2& at = out.at[at_index];
      out.offset[at_index] = at - measured_[at_index].position;
      if (d_min <= 0.0 || index < 0) continue;
      for (const auto& target : context_.stand_off_targets) {
        const Vector2 gap = at - (target.position + (static_cast<double>(n) * context_.step_s) * target.velocity);
        const double d = std::sqrt(gap.squaredNorm() + 1e-12);
        if (d >= d_min) continue;
        const double shortfall = (d_min - d) / d_min;
        out.penalty += stand_off_weight_ * shortfall * shortfall;
        if (with_gradient) out.penalty_gradient[at_index] -= (2.0 * stand_off_weight_ * shortfall / (d_min * d)) * gap;
      }
    }
  }
  return out;
}

void HorizonPlan::positions_adjoint(const double* parameters, const std::vector<Vector2>& d_at,
                                    double* gradient) const {
  const std::size_t platforms = context_.platforms.size();
  for (std::size_t i = 0; i < planned_.size(); ++i) {
    const auto k = static_cast<std::size_t>(planned_[i]);
    // Step n's velocity moves every later position: the sensitivities add up
    // from the last step back.
    Vector2 later = Vector2::Zero();
    for (std::size_t n = static_cast<std::size_t>(steps_); n-- > 0;) {
      later += d_at[n * platforms + k];
      const std::size_t q = 2 * (n * planned_.size() + i);
      const Vector2 x(parameters[q], parameters[q + 1]);
      // v = v_max s(|x|) x with s(r) = tanh(r) / r: dv/dx = v_max (s I + x ds/dx').
      const double r2 = x.squaredNorm();
      double scale;
      Vector2 d_scale;
      if (r2 < 1e-12) {
        scale = 1.0 - r2 / 3.0;
        d_scale = -(2.0 / 3.0) * x;
      } else {
        const double r = std::sqrt(r2);
        const double th = std::tanh(r);
        scale = th / r;
        d_scale = ((1.0 - th * th) / r - th / r2) / r * x;
      }
      const Vector2 d_x = context_.step_s * max_speed_[i] * (scale * later + d_scale * x.dot(later));
      gradient[q] += d_x.x();
      gradient[q + 1] += d_x.y();
    }
  }
}

double HorizonPlan::step_forward(std::size_t c, std::size_t n, const Positions& where, StateMatrix& p,
                                 std::vector<StateMatrix>& before) const {
  // Every platform's gain is scored against the step's prior (the one-step
  // reward's convention); the updates follow one another.
  const std::size_t platforms = context_.platforms.size();
  const StateMatrix prior = p;
  bool updated = false;  // p still equals the step's prior
  double total = 0.0;
  for (std::size_t k = 0; k < platforms; ++k) {
    const std::size_t at = n * platforms + k;
    const Measured& m = measured_[at];
    if (!m.valid[c]) continue;
    before[at] = p;
    const Vector2& off = where.offset[at];
    if (!m.scalar) {
      const Lifted l = lifted(m.linearisation[c], off);
      total += gain(l, prior);
      update(l, p);
      updated = true;
      continue;
    }
    // The 1-D measurement, on H's non-zero columns only. A platform the plan
    // does not steer measures from where prepare() linearised.
    const LinearisationAtPose& l = m.linearisation[c];
    const bool planned = planned_index_[k] >= 0;
    double h[4];
    for (int i = 0; i < m.column_count; ++i) {
      const int col = m.columns[static_cast<std::size_t>(i)];
      h[i] = planned ? l.jacobian(0, col) + l.d_jacobian[0](0, col) * off[0] + l.d_jacobian[1](0, col) * off[1]
                     : l.jacobian(0, col);
    }
    const double r = planned ? l.noise(0, 0) + l.d_noise[0](0, 0) * off[0] + l.d_noise[1](0, 0) * off[1] : l.noise(0, 0);
    const double pd = planned ? l.detection + l.d_detection[0] * off[0] + l.d_detection[1] * off[1] : l.detection;
    auto project = [&](const StateMatrix& cov, double* u) {
      double s = 0.0;
      for (int i = 0; i < 4; ++i) {
        u[i] = 0.0;
        for (int j = 0; j < m.column_count; ++j) u[i] += cov(i, m.columns[static_cast<std::size_t>(j)]) * h[j];
      }
      for (int j = 0; j < m.column_count; ++j) s += h[j] * u[m.columns[static_cast<std::size_t>(j)]];
      return s;
    };
    double u[4];
    const double s_prior = project(prior, u);
    total += pd * scalar_divergence(form_, s_prior / r);
    const double s_now = updated ? project(p, u) : s_prior;
    // P+ = P - P_D P h' h P / (P_D s + r): the Kalman update with r / P_D.
    const double gain_factor = pd / (pd * s_now + r);
    for (int i = 0; i < 4; ++i) {
      const double cu = gain_factor * u[i];
      for (int j = i; j < 4; ++j) {
        p(i, j) -= cu * u[j];
        if (j != i) p(j, i) = p(i, j);
      }
    }
    updated = true;
  }
  return total;
}

void HorizonPlan::step_adjoint(std::size_t c, std::size_t n, const Positions& where, const StateMatrix& prior,
                               const std::vector<StateMatrix>& before, double seed, StateMatrix& d_p,
                               std::vector<Vector2>& d_at) const {
  const std::size_t platforms = context_.platforms.size();
  StateMatrix d_prior = StateMatrix::Zero();
  for (std::size_t k = platforms; k-- > 0;) {
    const std::size_t at = n * platforms + k;
    const Measured& m = measured_[at];
    if (!m.valid[c]) continue;
    const bool planned = planned_index_[k] >= 0;
    const Lifted l = planned ? lifted(m.linearisation[c], where.offset[at])
                             : Lifted{m.linearisation[c].jacobian, m.linearisation[c].noise,
                                      m.linearisation[c].detection};
    const StateMatrix& p = before[at];
    const StateMatrix g = 0.5 * (d_p + d_p.transpose());  // dJ/dP+ (P+ is symmetric)
    MeasurementJacobian d_h;
    Small d_r;
    double d_pd = 0.0;
    if (l.h.rows() == 1) {
      const StateVector h = l.h.row(0).transpose();
      const double r = l.r(0, 0);
      // The gain pd f(h' prior h / r).
      const StateVector u_prior = prior * h;
      const double psi = h.dot(u_prior) / r;
      const double d_psi = seed * l.pd * scalar_divergence_slope(form_, psi);
      d_pd = seed * scalar_divergence(form_, psi);
      const double d_s_prior = d_psi / r;
      double d_r_value = -d_psi * psi / r;
      d_prior.noalias() += d_s_prior * h * h.transpose();
      StateVector d_h_vector = 2.0 * d_s_prior * u_prior;
      // The update P+ = P - k u u', u = P h, k = pd / (pd h'u + r).
      const StateVector u = p * h;
      const double s = h.dot(u);
      const double denom = l.pd * s + l.r(0, 0);
      const double k_gain = l.pd / denom;
      const StateVector gu = g * u;
      const double d_k = -u.dot(gu);
      const StateVector d_u = -2.0 * k_gain * gu;
      d_pd += d_k * r / (denom * denom);
      const double d_s = -d_k * l.pd * l.pd / (denom * denom);
      d_r_value += -d_k * l.pd / (denom * denom);
      d_p.noalias() += d_s * h * h.transpose();
      d_h_vector += 2.0 * d_s * u + p * d_u;
      add_symmetric_outer(d_p, 1.0, d_u, h);
      d_h = d_h_vector.transpose();
      d_r = Small::Constant(1, 1, d_r_value);
    } else {
      // The gain pd D(R, H prior H').
      const Small s_prior = l.h * prior * l.h.transpose();
      d_pd = seed * divergence(form_, l.r, s_prior);
      Small d_s_prior;
      divergence_adjoint(form_, l.r, s_prior, seed * l.pd, d_r, d_s_prior);
      const Small d_s_sym = 0.5 * (d_s_prior + d_s_prior.transpose());
      d_prior.noalias() += l.h.transpose() * d_s_sym * l.h;
      d_h = 2.0 * d_s_sym * l.h * prior;
      // The update P+ = P - pd A S^-1 A', A = P H', S = pd H A + R.
      const Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, 2> a = p * l.h.transpose();
      const Small inn = l.pd * (l.h * a) + l.r;
      const Small inverse = inn.rows() == 1 ? Small::Constant(1, 1, 1.0 / inn(0, 0)) : inverse2(inn);
      const Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, 2> gain_matrix = a * inverse;
      Eigen::Matrix<double, 4, Eigen::Dynamic, 0, 4, 2> d_a = -2.0 * l.pd * g * gain_matrix;
      const Small d_inn = l.pd * gain_matrix.transpose() * g * gain_matrix;
      d_pd += -(g.cwiseProduct(gain_matrix * a.transpose())).sum() + d_inn.cwiseProduct(l.h * a).sum();
      d_r += d_inn;
      d_h += l.pd * d_inn * a.transpose();
      d_a += l.pd * l.h.transpose() * d_inn;
      d_p.noalias() += d_a * l.h;
      d_h += d_a.transpose() * p;
    }
    if (!planned) continue;
    const LinearisationAtPose& lin = m.linearisation[c];
    for (int e = 0; e < 2; ++e) {
      d_at[at][e] += d_h.cwiseProduct(lin.d_jacobian[static_cast<std::size_t>(e)]).sum() +
                     d_r.cwiseProduct(lin.d_noise[static_cast<std::size_t>(e)]).sum() +
                     d_pd * lin.d_detection[static_cast<std::size_t>(e)];
    }
  }
  d_p += d_prior;
}

double HorizonPlan::value(const double* parameters, double* gradient) const {
  const bool with_gradient = gradient != nullptr;
  const Positions where = positions(parameters, with_gradient);
  const std::size_t platforms = context_.platforms.size();
  const auto steps = static_cast<std::size_t>(steps_);
  std::vector<Vector2> d_at(with_gradient ? steps * platforms : 0, Vector2::Zero());
  std::vector<StateMatrix> priors(steps);
  std::vector<StateMatrix> before(steps * platforms);
  double total = 0.0;
  for (std::size_t c = 0; c < components_.size(); ++c) {
    StateMatrix p = components_[c].covariance;
    double component_total = 0.0;
    for (std::size_t n = 0; n < steps; ++n) {
      priors[n] = p;
      component_total += step_forward(c, n, where, p, before);
      if (n + 1 < steps) predict(p);
    }
    total += components_[c].weight * component_total;
    if (!with_gradient) continue;
    StateMatrix d_p = StateMatrix::Zero();
    const double seed = components_[c].weight / static_cast<double>(platforms);
    for (std::size_t n = steps; n-- > 0;) {
      if (n + 1 < steps) predict_adjoint(d_p);
      step_adjoint(c, n, where, priors[n], before, seed, d_p, d_at);
    }
  }
  if (with_gradient) {
    for (std::size_t i = 0; i < d_at.size(); ++i) d_at[i] -= where.penalty_gradient[i];
    std::fill(gradient, gradient + parameter_count(), 0.0);
    positions_adjoint(parameters, d_at, gradient);
  }
  return total / static_cast<double>(platforms) - where.penalty;
}

}  // namespace infosched
