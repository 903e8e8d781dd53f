#include "control/Cpg.h"

#include <stdexcept>

#include "world/Gaits.h"

namespace amos::control {

double validateC(double c) {
  if (!(c > 0.0 && c <= kMaxC))
    throw std::invalid_argument("CPG parameter c = " + std::to_string(c) +
                                " is outside (0, 0.19]");
  return c;
}

double gaitByName(const std::string& name) {
  if (const world::Gait* g = world::findGait(name)) return g->c;
  throw std::invalid_argument("unknown gait name '" + name + "'");
}

Cpg::Cpg() {
  net.w(0, 0) = net.w(1, 1) = 1.4;
  net.act.setConstant(0.1);
  net.out.setConstant(0.1);
}

void Cpg::step(double c) {
  net.w(0, 1) = 0.18 + c;
  net.w(1, 0) = -0.18 - c;
  net.step();
}

}  // namespace amos::control
