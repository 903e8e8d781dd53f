#include "model/ImplicitContactSolve.h"

#include <cmath>
#include <stdexcept>

namespace amos::model {

void ImplicitContactSolve::setBase(const double* m, int n) {
  if (n > kMax) throw std::length_error("ImplicitContactSolve: more than 32 mobilities");
  n_ = n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) base_[i * kMax + j] = m[i * n + j];
}

void ImplicitContactSolve::begin(const double* rhs) {
  a_ = base_;
  for (int i = 0; i < n_; ++i) b_[i] = rhs[i];
}

void ImplicitContactSolve::addRow(const int* index, const double* value, int count, double w, double rhsScale) {
  for (int p = 0; p < count; ++p) {
    b_[index[p]] -= rhsScale * value[p];
    for (int q = 0; q < count; ++q)
      if (index[q] <= index[p]) a_[index[p] * kMax + index[q]] += w * value[p] * value[q];
  }
}

bool ImplicitContactSolve::solve(double* x) {
  const int n = n_;
  for (int j = 0; j < n; ++j) {  // a = L L', L in the lower triangle
    double* rj = &a_[j * kMax];
    double d = rj[j];
    for (int k = 0; k < j; ++k) d -= rj[k] * rj[k];
    if (!(d > 0)) return false;
    rj[j] = std::sqrt(d);
    const double inv = 1 / rj[j];
    for (int i = j + 1; i < n; ++i) {
      double* ri = &a_[i * kMax];
      double s = ri[j];
      for (int k = 0; k < j; ++k) s -= ri[k] * rj[k];
      ri[j] = s * inv;
    }
  }
  for (int i = 0; i < n; ++i) {  // L y = b
    double s = b_[i];
    for (int k = 0; k < i; ++k) s -= a_[i * kMax + k] * x[k];
    x[i] = s / a_[i * kMax + i];
  }
  for (int i = n - 1; i >= 0; --i) {  // L' x = y
    double s = x[i];
    for (int k = i + 1; k < n; ++k) s -= a_[k * kMax + i] * x[k];
    x[i] = s / a_[i * kMax + i];
  }
  return true;
}

}  // namespace amos::model
