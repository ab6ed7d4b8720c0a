// The joint reward's expectation over detection patterns against the plain
// enumeration: every pattern's Psi_S cut out of Psi and its divergence from
// Psi_S's eigenvalues (expected_divergence.hpp), weighted by the pattern's
// probability. Any shortcut that is not exact (a pattern left out, a minor
// taken from the wrong parent, a probability rounded) moves the sum by far
// more than the 1e-12 allowed: that is the rounding of a few dozen terms.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <vector>

#include "infosched/math/random.hpp"
#include "infosched/reward/detection_patterns.hpp"
#include "infosched/reward/expected_divergence.hpp"

namespace infosched {
namespace {

double plain_enumeration(const DivergenceForm& form, const Eigen::MatrixXd& psi, const std::vector<double>& pd) {
  const int k = static_cast<int>(psi.rows());
  double total = 0.0;
  for (unsigned s = 1; s < (1u << k); ++s) {
    double probability = 1.0;
    std::vector<int> rows;
    for (int i = 0; i < k; ++i) {
      const bool in = (s >> i) & 1u;
      probability *= in ? pd[static_cast<std::size_t>(i)] : 1.0 - pd[static_cast<std::size_t>(i)];
      if (in) rows.push_back(i);
    }
    const int n = static_cast<int>(rows.size());
    StackedMatrix sub(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) sub(i, j) = psi(rows[static_cast<std::size_t>(i)], rows[static_cast<std::size_t>(j)]);
    const double f =
        form.kind == DivergenceForm::Kind::kRenyi ? expected_renyi(sub, form.alpha) : expected_kl(sub);
    total += probability * f;
  }
  return total;
}

// Psi = W P W' of k measurements of a 4-D state (rank 4 at most: for k > 4
// it is singular, as the stacked Psi of many bearings is), at `scale`.
Eigen::MatrixXd random_psi(int k, double scale, RandomGenerator& rng) {
  Eigen::MatrixXd a(4, 4), w(k, 4);
  for (int i = 0; i < 16; ++i) a(i) = 2.0 * uniform01(rng) - 1.0;
  for (int i = 0; i < 4 * k; ++i) w(i) = 2.0 * uniform01(rng) - 1.0;
  const Eigen::MatrixXd p = a * a.transpose() + 0.1 * Eigen::MatrixXd::Identity(4, 4);
  const Eigen::MatrixXd psi = scale * w * p * w.transpose();
  return 0.5 * (psi + psi.transpose());
}

TEST(DetectionPatterns, EqualThePlainEnumerationOnRandomBeliefs) {
  auto rng = make_keyed_generator(41);
  DetectionPatternWorkspace work;
  const std::vector<DivergenceForm> forms{{DivergenceForm::Kind::kRenyi, 0.5, false},
                                          {DivergenceForm::Kind::kRenyi, 0.1, false},
                                          {DivergenceForm::Kind::kRenyi, 0.9, false},
                                          {DivergenceForm::Kind::kKullbackLeibler, 1.0, false}};
  int checked = 0;
  for (int k = 1; k <= kMaxPatternMeasurements; ++k) {
    for (const double scale : {1e-4, 1e-1, 1.0, 30.0, 1e4}) {
      for (int trial = 0; trial < 4; ++trial) {
        const Eigen::MatrixXd psi = random_psi(k, scale, rng);
        // P_D from 0.05 to 1, and now and then exactly 0 or 1 (a sensor that
        // cannot see the component, one that always does).
        std::vector<double> pd(static_cast<std::size_t>(k));
        for (double& p : pd) {
          const double u = uniform01(rng);
          p = u < 0.1 ? 0.0 : u < 0.2 ? 1.0 : 0.05 + 0.95 * uniform01(rng);
        }
        const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> row_major = psi;
        for (const DivergenceForm& form : forms) {
          const double expected = plain_enumeration(form, psi, pd);
          const double got = expected_over_detection_patterns(form, k, row_major.data(), k, pd.data(), work);
          EXPECT_NEAR(got, expected, 1e-12 * std::abs(expected) + 1e-300)
              << "k " << k << " scale " << scale << " alpha " << form.alpha;
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, kMaxPatternMeasurements * 5 * 4 * 4);
}

TEST(DetectionPatterns, ReadPsiWithItsStride) {
  // Psi held inside a larger row-major array: only its k x k corner counts.
  auto rng = make_keyed_generator(43);
  DetectionPatternWorkspace work;
  const DivergenceForm renyi{DivergenceForm::Kind::kRenyi, 0.5, false};
  const Eigen::MatrixXd psi = random_psi(3, 2.0, rng);
  std::vector<double> wide(3 * 8, 1e6);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) wide[static_cast<std::size_t>(i * 8 + j)] = psi(i, j);
  const std::vector<double> pd{0.9, 0.5, 0.2};
  EXPECT_NEAR(expected_over_detection_patterns(renyi, 3, wide.data(), 8, pd.data(), work),
              plain_enumeration(renyi, psi, pd), 1e-12 * plain_enumeration(renyi, psi, pd));
}

TEST(DetectionPatterns, MeasurementsThatNeverArriveAddNothing) {
  // A measurement with P_D = 0 changes nothing whatever its Psi entries; with
  // every P_D = 1 the sum is the divergence of the whole stack.
  auto rng = make_keyed_generator(47);
  DetectionPatternWorkspace work;
  const DivergenceForm renyi{DivergenceForm::Kind::kRenyi, 0.5, false};
  const Eigen::MatrixXd psi = random_psi(4, 5.0, rng);
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> row_major = psi;
  const std::vector<double> with_silent{0.7, 0.0, 0.4, 0.9}, without{0.7, 0.4, 0.9};
  Eigen::MatrixXd reduced(3, 3);
  const int keep[3] = {0, 2, 3};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) reduced(i, j) = psi(keep[i], keep[j]);
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> reduced_rows = reduced;
  const double three = expected_over_detection_patterns(renyi, 3, reduced_rows.data(), 3, without.data(), work);
  EXPECT_NEAR(expected_over_detection_patterns(renyi, 4, row_major.data(), 4, with_silent.data(), work), three,
              1e-13 * three);
  const std::vector<double> certain(4, 1.0);
  const double whole = expected_renyi(StackedMatrix(psi), 0.5);
  EXPECT_NEAR(expected_over_detection_patterns(renyi, 4, row_major.data(), 4, certain.data(), work), whole,
              1e-13 * whole);
}

}  // namespace
}  // namespace infosched
