// Shared helpers: the synthetic inputs of the reference vectors.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "control/Controller.h"

namespace amos::control::test {

// "Flat ground, stance": every raw sensor 0 except the six foot contacts at 1.
inline OriginalSensors flatGround() {
  OriginalSensors s;
  s.fs.fill(1.0);
  return s;
}

// Tracks the largest deviation per column and the first row where it exceeded tol.
struct Deviation {
  double max = 0.0;
  long first_bad = -1;
  void add(double got, double want, long row, double tol) {
    const double d = std::fabs(got - want);
    if (!(d <= max)) max = d;  // NaN-safe
    if (!(d <= tol) && first_bad < 0) first_bad = row;
  }
};

}  // namespace amos::control::test
