// The implicit contact step's Cholesky solve against a plain Gaussian elimination of the
// same matrix: base plus rank-one contact terms, and its refusal of an indefinite matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "model/ImplicitContactSolve.h"

using amos::model::ImplicitContactSolve;

namespace {

std::vector<double> gauss(std::vector<double> a, std::vector<double> b, int n) {
  for (int c = 0; c < n; ++c) {
    int p = c;
    for (int r = c + 1; r < n; ++r)
      if (std::abs(a[r * n + c]) > std::abs(a[p * n + c])) p = r;
    for (int k = 0; k < n; ++k) std::swap(a[c * n + k], a[p * n + k]);
    std::swap(b[c], b[p]);
    for (int r = c + 1; r < n; ++r) {
      const double f = a[r * n + c] / a[c * n + c];
      for (int k = c; k < n; ++k) a[r * n + k] -= f * a[c * n + k];
      b[r] -= f * b[c];
    }
  }
  std::vector<double> x(n);
  for (int r = n - 1; r >= 0; --r) {
    double s = b[r];
    for (int k = r + 1; k < n; ++k) s -= a[r * n + k] * x[k];
    x[r] = s / a[r * n + r];
  }
  return x;
}

}  // namespace

TEST(ImplicitContactSolve, EqualsADenseSolveOfBasePlusContactTerms) {
  const int n = 25;
  std::vector<double> base(n * n), rhs(n);
  for (int i = 0; i < n; ++i) {  // a symmetric, diagonally dominant mass matrix
    rhs[i] = std::sin(1.0 + i);
    for (int j = 0; j < n; ++j) base[i * n + j] = i == j ? 2.0 + 0.1 * i : 0.3 / (1 + std::abs(i - j));
  }
  const int idx1[] = {0, 3, 4, 5, 24}, idx2[] = {1, 2, 20};
  const double v1[] = {0.5, -1.0, 0.2, 0.7, 0.1}, v2[] = {1.0, 0.4, -0.3};
  const double w1 = 0.8, s1 = 0.05, w2 = 0.3, s2 = -0.02;
  ImplicitContactSolve solve;
  solve.setBase(base.data(), n);
  solve.begin(rhs.data());
  solve.addRow(idx1, v1, 5, w1, s1);
  solve.addRow(idx2, v2, 3, w2, s2);
  std::vector<double> x(n);
  ASSERT_TRUE(solve.solve(x.data()));

  std::vector<double> a = base, b = rhs;
  auto add = [&](const int* idx, const double* v, int m, double w, double s) {
    for (int p = 0; p < m; ++p) {
      b[idx[p]] -= s * v[p];
      for (int q = 0; q < m; ++q) a[idx[p] * n + idx[q]] += w * v[p] * v[q];
    }
  };
  add(idx1, v1, 5, w1, s1);
  add(idx2, v2, 3, w2, s2);
  const std::vector<double> ref = gauss(a, b, n);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(x[i], ref[i], 1e-12) << i;

  // begin() starts again from the base: the same solve without the rows is the base's.
  solve.begin(rhs.data());
  ASSERT_TRUE(solve.solve(x.data()));
  const std::vector<double> plain = gauss(base, rhs, n);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(x[i], plain[i], 1e-12) << i;
}

TEST(ImplicitContactSolve, RefusesAnIndefiniteMatrixAndTooManyMobilities) {
  const double m[] = {1, 2, 2, 1};  // eigenvalues 3 and -1
  const double rhs[] = {1, 1};
  ImplicitContactSolve solve;
  solve.setBase(m, 2);
  solve.begin(rhs);
  double x[2];
  EXPECT_FALSE(solve.solve(x));
  std::vector<double> big(33 * 33, 0.0);
  EXPECT_THROW(solve.setBase(big.data(), 33), std::length_error);
}
