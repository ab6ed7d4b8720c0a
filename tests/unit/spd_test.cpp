#include "infosched/math/spd.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "infosched/math/types.hpp"

namespace infosched {
namespace {

TEST(CheckedCholesky, FactorsAnSpdMatrix) {
  StateMatrix a;
  a << 4, 1, 0, 0, 1, 3, 0.5, 0, 0, 0.5, 2, 0.1, 0, 0, 0.1, 1;
  const auto llt = checked_cholesky(a, "test");
  const StateMatrix l = llt.matrixL();
  EXPECT_NEAR((l * l.transpose() - a).norm(), 0.0, 1e-12);
}

TEST(CheckedCholesky, ReportsWhatIsWrong) {
  Matrix2 indefinite;
  indefinite << 1, 2, 2, 1;
  try {
    checked_cholesky(indefinite, "innovation covariance");
    FAIL() << "expected NotPositiveDefiniteError";
  } catch (const NotPositiveDefiniteError& e) {
    EXPECT_NE(std::string(e.what()).find("innovation covariance: matrix is not positive definite"),
                      std::string::npos)
        << e.what();
  }
  Matrix2 asymmetric;
  asymmetric << 1, 0.5, 0, 1;
  EXPECT_THROW(checked_cholesky(asymmetric, "x"), NotPositiveDefiniteError);
  Matrix2 nan = Matrix2::Identity();
  nan(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(checked_cholesky(nan, "x"), NotPositiveDefiniteError);
}

TEST(RepairedCovariance, LiftsSmallEigenvaluesAndKeepsGoodOnes) {
  Matrix2 good;
  good << 2, 0.3, 0.3, 1;
  EXPECT_NEAR((repaired_covariance(good, 1e-9, "x") - good).norm(), 0.0, 1e-15);
  Matrix2 bad;
  bad << 1, 1, 1, 1 - 1e-14;  // rounding made it slightly indefinite
  const Matrix2 fixed = repaired_covariance(bad, 1e-9, "x");
  EXPECT_TRUE(is_symmetric_positive_definite(fixed));
  EXPECT_NEAR((fixed - bad).norm(), 0.0, 1e-8);
}

TEST(Symmetrised, AveragesWithTranspose) {
  Matrix2 a;
  a << 1, 2, 4, 3;
  const Matrix2 s = symmetrised(a);
  EXPECT_DOUBLE_EQ(s(0, 1), 3.0);
  EXPECT_DOUBLE_EQ(s(1, 0), 3.0);
}

}  // namespace
}  // namespace infosched
