// BJC, neural learning circuit (input correlation learning), one per front US sensor.
// x1 (predictive, CS): two low-pass stages of US/Theta. x0 (reflex, UCS): zero while
// US < Theta, else a fast-rising trace of (US - Theta) clipped at 1, low-passed again and
// zeroed below 0.1. Learner output  rho0*x0 + rho1*x1  (linear neuron); rho1 grows by
// mu*x1*dx0 on positive one-step changes of x0 only (it never decreases). The output
// is prolonged by a low-pass whose pole depends on rho1, delayed, scaled by 2 and clipped
// at 1: that is the BJC's UP input.
#pragma once

#include "control/DelayLine.h"

namespace amos::control {

struct IcoParams {
  double theta = 0.85;   // reflex threshold on the US signal
  double mu = 0.01;      // learning rate (paper: 0.01 exp. 1-2, 0.1 exp. 3)
  double rho0 = 0.01;    // reflex weight (the code's value; the paper writes 0.1)
  double omega = 1.0;    // scale of rho1 where it is used (energy study: 0.1, 1, 10)
  bool learning = true;  // rho1 update on/off
};

struct IcoLearner {
  double a1 = 0.0, x1 = 0.0;  // predictive activity / output
  double a0 = 0.0, x0 = 0.0;  // reflex activity / output
  double d_reflex = 0.0, drho1 = 0.0;
  double rho1 = 0.0;
  double learner = 0.0;       // learner output
  double dyn_lowpass = 0.99;  // pole of the prolongation low-pass
  double prolong = 0.0;
  double bjc_in = 0.0;        // delayed, scaled, clipped: the BJC input of this step
  bool reflex_latch = false;  // set once x0 > 0.9 (ran into the obstacle); the caller clears it
  DelayLine delay;

  explicit IcoLearner(int delaySteps = 100) : delay(2 * delaySteps + 1) {}
  // us: raw US signal (range-d)/range. delaySteps: the output delay (100 in the original).
  void step(double us, const IcoParams& p, int delaySteps);
  // What the original harness clears when it puts the robot back (its resetSignals()): the
  // latch, x0, x1, the prolonged output, the BJC input and the delay line. The activities a0
  // and a1, rho1 and the learner output are kept, as there.
  void clearSignals();
};

}  // namespace amos::control
