#include "world/Gaits.h"

namespace amos::world {

const std::vector<Gait>& gaits() {
  static const std::vector<Gait> g = {{"wave", 0.03},       {"tetrapod", 0.06},    {"caterpillar", 0.09},
                                      {"intermixed", 0.12}, {"slow-tripod", 0.15}, {"fast-tripod", 0.18}};
  return g;
}

const Gait* findGait(const std::string& name) {
  for (const Gait& g : gaits())
    if (g.name == name) return &g;
  return nullptr;
}

std::string gaitNames(const std::string& separator) {
  std::string s;
  for (const Gait& g : gaits()) s += (s.empty() ? "" : separator) + g.name;
  return s;
}

}  // namespace amos::world
