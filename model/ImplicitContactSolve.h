// The per-step linear solve of an implicit contact step: a symmetric positive-definite
// base matrix (M + A + h B, set once per control period) plus rank-one terms w J'J for each
// pushing contact, solved by Cholesky. Hand-written for AMOS II's 25 mobilities: a
// general library's blocked factorisation costs several times more at this size.
#pragma once

#include <array>

namespace amos::model {

class ImplicitContactSolve {
 public:
  static constexpr int kMax = 32;  // mobilities at most (AMOS II has 25)
  void setBase(const double* rowMajor, int n);  // the period's matrix; throws if n > kMax
  void begin(const double* rhs);                // this step: base and right-hand side
  // w * row row' onto the matrix and -rhsScale * row onto the right-hand side, for a
  // sparse row given as (index, value) pairs.
  void addRow(const int* index, const double* value, int count, double w, double rhsScale);
  bool solve(double* x);  // false: not positive definite

 private:
  int n_ = 0;
  std::array<double, kMax * kMax> base_{}, a_{};  // row-major; only the lower triangle is used
  std::array<double, kMax> b_{};
};

}  // namespace amos::model
