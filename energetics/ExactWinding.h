// Closed-form solution of a servo's armature circuit over one step with its inputs held.
//
// With the PWM duty d and the joint speed omega constant over [0, dt], the averaged circuit
// L di/dt = d U - R i - K omega is linear with constant coefficients:
//     i(t) = i_ss + (i_0 - i_ss) e^{-t/tau},  i_ss = (d U - K omega)/R,  tau = L/R.
// Every quantity the bus needs is an integral of that exponential, so it has a closed
// form too: the charge (integral of i), the copper loss (R times the integral of i^2) and
// the positive part of the bridge current d*i, which changes sign at most once because
// i(t) is monotone. The bus total of 19 servos with the same tau (one datasheet for all)
// is again A + B e^{-t/tau}, so its clamp at zero is exact as well.
//
// This is what CVODE integrates to its tolerance; here it costs one exp per step, so the
// energy can follow every physics step for free. ServoBus keeps CVODE as the reference
// the tests compare against (BusIntegrator::Cvode).
#pragma once

namespace amos::energetics {

struct WindingStep {
  double i_end = 0;   // winding current at dt [A]
  double charge = 0;  // integral of i over [0, dt] [A s]
  double bridge_positive = 0;  // integral of max(0, d*i) over [0, dt] [A s]
  double i_squared = 0;        // integral of i^2 over [0, dt] [A^2 s]
};

// The exponentials of one step length, shared by every winding with the same tau.
struct WindingDecay {
  double tau = 0, dt = 0;
  double decay = 0;   // 1 - e^{-dt/tau}
  double decay2 = 0;  // 1 - e^{-2 dt/tau}
  static WindingDecay of(double tau, double dt);
};

// One winding over [0, dt] from current i0 with steady current i_ss.
WindingStep integrateWinding(double i0, double i_ss, double duty, const WindingDecay& e);
inline WindingStep integrateWinding(double i0, double i_ss, double tau, double duty, double dt) {
  return integrateWinding(i0, i_ss, duty, WindingDecay::of(tau, dt));
}

// Integral over [0, dt] of max(0, a + b e^{-t/tau}) (monotone in t: at most one crossing).
double positivePartIntegral(double a, double b, const WindingDecay& e);
inline double positivePartIntegral(double a, double b, double tau, double dt) {
  return positivePartIntegral(a, b, WindingDecay::of(tau, dt));
}

}  // namespace amos::energetics
