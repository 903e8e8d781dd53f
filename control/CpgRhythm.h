// The CPG's rhythm against c, from the controller alone (the study's Fig. 6B): the SO(2)
// oscillator is stepped from its start state, the first `settle_steps` are dropped (the
// transient onto the limit cycle), and the periods between successive upward zero crossings
// of output 0 are measured with linear interpolation between steps. The rhythm is in
// control steps, so its frequency in Hz is the control rate over the period: the same c
// walks 2.7x faster on the real robot's 27 Hz loop than in the original 10 Hz simulation.
#pragma once

namespace amos::control {

struct CpgRhythm {
  double c = 0;
  int cycles = 0;             // periods measured
  double period_steps = 0;    // mean period [control steps]
  double period_sd_steps = 0; // their spread (sample SD; the limit cycle makes it ~0)
  double amplitude = 0;       // half the peak-to-peak of output 0 over the measured cycles
  double frequencyHz(double control_rate_hz) const { return control_rate_hz / period_steps; }
};

// Throws std::invalid_argument for c outside (0, 0.19] (validateC), settle_steps < 0,
// cycles < 2, or if `cycles` periods do not occur within 2000 * (cycles + 2) steps (no
// oscillation).
CpgRhythm measureCpgRhythm(double c, int settle_steps = 2000, int cycles = 20);

}  // namespace amos::control
