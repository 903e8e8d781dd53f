#include "control/Preprocessing.h"

#include <cmath>

namespace amos::control {

void FootPrepro::step(const std::array<double, kLegs>& fc) {
  for (int l = 0; l < kLegs; ++l) {
    const double m = ((fc[l] - 1) / (0 - 1)) * 2.0 - 1.0 > 0.9 ? 1.0 : -1.0;
    out[l] = std::tanh(m * 5.0 + out[l] * 2.0);
  }
}

void IrPrepro::step(const std::array<double, kLegs>& ir) {
  for (int l = 0; l < kLegs; ++l) {
    acc[l] = (ir[l] > 0.4 ? 1.0 : 0.0) * 1.0 + acc[l] * 0.5;
    out[l] = acc[l] > 0.05 ? 1.0 : 0.0;
  }
}

}  // namespace amos::control
