// ρ1* and convergence time per (gait, height) pair of experiment "weights", computed once
// for Figs. 9 and 10 and the summary: from the learn records (records/LearnAggregate.h),
// else from a weights.json table.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "records/LearnRecord.h"
#include "reports/Inputs.h"
#include "reports/Section.h"

namespace amos::reports {

struct WeightPair {
  std::vector<records::LearnRecord> runs;
  int n = 0, conv = 0, nMean = 0, nTime = 0;  // runs, converged runs, runs the mean is over, runs with a time
  double mean = kNaN, sd = kNaN, frac = kNaN, tmean = kNaN, tsd = kNaN;
  bool fromTable = false;
};

struct WeightPairs {
  std::map<std::pair<std::string, double>, WeightPair> pairs;  // (gait, h_m rounded to 10 µm)
  std::vector<std::string> gaits;  // in the study's order
  std::string source;              // "the weights experiment's learning runs" or the weights.json path
  // The times are of rho1's last change, not of the declared convergence: a weights.json
  // written before issue 29 (no "convergence_time": "declared"), which cannot be converted.
  bool last_change_times = false;
};

// Throws InputError for a record or cell without height and gait.
WeightPairs weightPairs(const Inputs& in);

}  // namespace amos::reports
