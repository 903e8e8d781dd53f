// The aggregation of the learned weight rho1* over the learning runs of one cell (a
// (height, gait) pair of experiment 2, an obstacle of experiment 3): the one computation
// behind the run's tables (tables/*.csv, weights.json) and the bundle's Figs. 9-11, so they
// cannot disagree. The policy (docs/experiments.md, "The learned-weights table"):
//   - n counts every run of the cell; a diverged run (outcome "diverged": the simulation
//     blew up) is counted in n and n_diverged and in nothing else;
//   - a run converged when it did not diverge and its outcome is "converged" (or, in
//     records of other writers, its "converged" is true);
//   - rho1* is the mean +- SD (records/Stats.h: SD undefined for fewer than 2 values) over
//     the converged runs' rho1 (basis "converged"); when no converged run has one, over
//     every run that did not diverge (basis "all"); runs without a finite rho1 do not count;
//   - the convergence time is over the converged runs that recorded one;
//   - converged_fraction = n_converged / n (0 for an empty cell).
#pragma once

#include <string>
#include <vector>

#include "records/LearnRecord.h"
#include "records/Stats.h"

namespace amos::records {

struct LearnCell {
  int n = 0, n_converged = 0, n_diverged = 0;
  std::string basis = "converged";  // "converged" or "all" (see above)
  Stats rho1;                       // over the basis; rho1.n: the runs the mean is over
  Stats convergence_time_s;         // over the converged runs with a time
  double convergedFraction() const { return n > 0 ? static_cast<double>(n_converged) / n : 0.0; }
};

LearnCell aggregateLearning(const std::vector<LearnRecord>& runs);

}  // namespace amos::records
