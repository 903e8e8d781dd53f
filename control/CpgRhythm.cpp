#include "control/CpgRhythm.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "control/Cpg.h"

namespace amos::control {

CpgRhythm measureCpgRhythm(double c, int settle_steps, int cycles) {
  validateC(c);
  if (settle_steps < 0) throw std::invalid_argument("CPG rhythm: settle steps must be >= 0");
  if (cycles < 2) throw std::invalid_argument("CPG rhythm: at least 2 cycles are needed for a period's spread");
  // Room for every cycle even at the slowest c (period ~180 steps at c = 0.005; at most a few
  // hundred at c -> 0), so any cycle count the caller asks for can be measured.
  const long kMaxSteps = 2000L * (cycles + 2);
  Cpg cpg;
  for (int i = 0; i < settle_steps; ++i) cpg.step(c);
  std::vector<double> crossings;  // upward zero crossings of output 0, in steps after settling
  double prev = cpg.net.out(0), lo = prev, hi = prev;
  for (long t = 1; t <= kMaxSteps && static_cast<int>(crossings.size()) <= cycles; ++t) {
    cpg.step(c);
    const double o = cpg.net.out(0);
    if (prev < 0 && o >= 0) crossings.push_back(static_cast<double>(t - 1) + prev / (prev - o));
    if (!crossings.empty()) lo = std::min(lo, o), hi = std::max(hi, o);
    prev = o;
  }
  if (static_cast<int>(crossings.size()) <= cycles)
    throw std::invalid_argument("CPG rhythm: c = " + std::to_string(c) + " gave no " + std::to_string(cycles) +
                                " cycles within " + std::to_string(kMaxSteps) + " steps");
  CpgRhythm r;
  r.c = c;
  r.cycles = cycles;
  r.period_steps = (crossings.back() - crossings.front()) / cycles;
  double ss = 0;
  for (int k = 0; k < cycles; ++k) {
    const double d = crossings[k + 1] - crossings[k] - r.period_steps;
    ss += d * d;
  }
  r.period_sd_steps = std::sqrt(ss / (cycles - 1));
  r.amplitude = (hi - lo) / 2;
  return r;
}

}  // namespace amos::control
