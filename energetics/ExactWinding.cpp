#include "energetics/ExactWinding.h"

#include <cmath>

namespace amos::energetics {
namespace {

// Integral of a + b e^{-t/tau} over [t0, t1]; expm1 keeps it exact for t1 - t0 << tau.
double linearPlusExp(double a, double b, double tau, double t0, double t1) {
  return a * (t1 - t0) - b * tau * std::exp(-t0 / tau) * std::expm1(-(t1 - t0) / tau);
}

}  // namespace

WindingDecay WindingDecay::of(double tau, double dt) {
  return {tau, dt, -std::expm1(-dt / tau), -std::expm1(-2.0 * dt / tau)};
}

double positivePartIntegral(double a, double b, const WindingDecay& e) {
  const double tau = e.tau, dt = e.dt;
  const double f0 = a + b;                     // value at t = 0
  const double f1 = a + b * (1.0 - e.decay);  // value at t = dt
  if (f0 >= 0 && f1 >= 0) return a * dt + b * tau * e.decay;
  if (f0 <= 0 && f1 <= 0) return 0;
  // One sign change, where a + b e^{-t/tau} = 0: t* = tau ln(-b/a), inside (0, dt).
  double ts = tau * std::log(-b / a);
  ts = ts < 0 ? 0 : (ts > dt ? dt : ts);
  return f0 > 0 ? linearPlusExp(a, b, tau, 0, ts) : linearPlusExp(a, b, tau, ts, dt);
}

WindingStep integrateWinding(double i0, double i_ss, double duty, const WindingDecay& e) {
  const double a = i0 - i_ss, tau = e.tau, dt = e.dt, decay = e.decay, decay2 = e.decay2;
  WindingStep s;
  s.i_end = i_ss + a * (1.0 - decay);
  s.charge = i_ss * dt + a * tau * decay;
  s.i_squared = i_ss * i_ss * dt + 2.0 * i_ss * a * tau * decay + a * a * 0.5 * tau * decay2;
  s.bridge_positive = positivePartIntegral(duty * i_ss, duty * a, e);
  return s;
}

}  // namespace amos::energetics
