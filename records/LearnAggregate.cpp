#include "records/LearnAggregate.h"

#include <cmath>


namespace amos::records {

LearnCell aggregateLearning(const std::vector<LearnRecord>& runs) {
  LearnCell c;
  std::vector<double> conv, all, times;
  for (const LearnRecord& r : runs) {
    ++c.n;
    if (r.diverged()) {
      ++c.n_diverged;
      continue;
    }
    if (std::isfinite(r.rho1)) all.push_back(r.rho1);
    if (!r.hasConverged()) continue;
    ++c.n_converged;
    if (std::isfinite(r.rho1)) conv.push_back(r.rho1);
    if (std::isfinite(r.convergence_time_s)) times.push_back(r.convergence_time_s);
  }
  c.basis = conv.empty() ? "all" : "converged";
  c.rho1 = stats(conv.empty() ? all : conv);
  c.convergence_time_s = stats(times);
  return c;
}

}  // namespace amos::records
