// The study's named gaits: the CPG parameter c of each (Fig. 8 of the paper), in the order
// of c. The controller (control::gaitByName), the commands' help and errors, the experiment
// grids and the report's figures all read this one list; a new gait is one line in Gaits.cpp.
#pragma once

#include <string>
#include <vector>

namespace amos::world {

struct Gait {
  std::string name;
  double c;  // CPG parameter, in (0, 0.19]
};

const std::vector<Gait>& gaits();
const Gait* findGait(const std::string& name);  // nullptr if none
// The names joined by `separator`: "wave|tetrapod|..." or "wave, tetrapod, ...".
std::string gaitNames(const std::string& separator);

}  // namespace amos::world
