#include "control/IcoLearning.h"

#include <cmath>

namespace amos::control {

void IcoLearner::step(double us, const IcoParams& p, int delaySteps) {
  a1 = 0.1 * ((1.0 / p.theta) * us) + 0.9 * a1;
  if (us < p.theta) {
    a0 = 0.0;
  } else {
    a0 = 0.01 * ((1.0 / 0.01) * (us - p.theta)) + 0.99 * a0;
    if (a0 > 1.0) a0 = 1.0;
  }
  const double x0Old = x0;
  x1 = 0.1 * a1 + (1.0 - 0.1) * x1;
  x0 = 0.1 * a0 + (1.0 - 0.1) * x0;
  if (x0 > 0.9) reflex_latch = true;
  if (x0 < 0.1) x0 = 0.0;  // dead zone: the reflex jumps from 0 to >= 0.1
  d_reflex = -x0Old + x0;

  drho1 = 0.0;
  if (p.learning && d_reflex > 0.0) {
    drho1 = p.mu * x1 * d_reflex;
    if (drho1 < 0.0) drho1 = 0.0;
  }
  rho1 += drho1;

  const double rho = p.omega * rho1;
  dyn_lowpass = 1.0 - (0.15 - 0.14 * std::exp(-rho));
  learner = p.rho0 * x0 + rho * x1;
  prolong = 0.1 * learner + dyn_lowpass * prolong;

  delay.write(prolong);
  bjc_in = 2.0 * delay.read(delaySteps);
  if (bjc_in > 1.0) bjc_in = 1.0;
  delay.advance();
}

void IcoLearner::clearSignals() {
  reflex_latch = false;
  x0 = x1 = prolong = bjc_in = 0.0;
  delay.clear();
}

}  // namespace amos::control
