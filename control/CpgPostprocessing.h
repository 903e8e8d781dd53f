// NLC module 2: CPG post-processing (PCPG). Each CPG output is thresholded at 0.85; the
// lengths of the last up and down phases are counted, and the output is a linear ramp
// rising over the up phase and falling over the down phase, clipped to [-1, 1]. This
// turns the CPG's near-sinusoid into a triangle wave with an adjustable duty cycle.
#pragma once

#include <array>

namespace amos::control {

struct CpgPostprocessing {
  struct Channel {
    double set = 0.0;        // thresholded CPG: +1 / -1 (0 before the first step)
    double count_up = 0.0, count_down = 0.0;  // steps in the current phase
    double len_up = 0.0, len_down = 0.0;      // length of the last completed phases
    double out = 0.0;
  };
  std::array<Channel, 2> ch{};
  // cpg: the CPG outputs of the previous step (one neural layer of delay).
  void step(const std::array<double, 2>& cpg);
};

}  // namespace amos::control
