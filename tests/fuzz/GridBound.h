// An upper bound on the runs of an experiment's grid (fuzz targets enumerate the grid only
// when it is small: a valid grid of millions of runs is slow to enumerate, not a bug).
#pragma once

#include <cstddef>

#include "experiments/Experiment.h"

namespace amos::fuzz {

inline double gridBound(const app::ExperimentConfig& c) {
  double obstacles = static_cast<double>(c.heights_m.size());
  for (const app::NamedObstacle& o : c.obstacles) obstacles += 1.0 + static_cast<double>(o.omegas.size());
  return obstacles * static_cast<double>(c.gaits.size()) *
         (1.0 + static_cast<double>(c.configs.size() + c.omegas.size())) * static_cast<double>(c.trials);
}

}  // namespace amos::fuzz
