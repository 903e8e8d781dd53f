// The learning record: what one learning run of `amos run weights|complex|convergence`
// leaves in records.jsonl beside the store's own fields (key, experiment, kind, params,
// seed, wall_s, series; docs/results.md). One struct and one to/from JSON for its writer
// (experiments/ExperimentRuns) and its readers (the run's tables, the aggregation of rho1*, the
// report bundle). The on-disk format is the one amos has always written.
#pragma once

#include <limits>
#include <nlohmann/json.hpp>
#include <string>

namespace amos::records {

struct LearnRecord {
  std::string outcome;  // converged | not-converged | diverged
  std::string reason;   // why the run stopped, in words
  double rho1 = std::numeric_limits<double>::quiet_NaN();  // mean of both sides at the end
  double rho1_right = std::numeric_limits<double>::quiet_NaN(), rho1_left = std::numeric_limits<double>::quiet_NaN();
  bool converged = false;
  // When converged (else NaN, null): the time convergence was declared (rho1's last change +
  // the criterion, the study's convergence time), and the time of the last change. Records
  // before issue 29 wrote the last change as convergence_time_s and had no
  // rho1_last_change_s; fromJson reads them so (their declared time is their time_s).
  double convergence_time_s = std::numeric_limits<double>::quiet_NaN();
  double rho1_last_change_s = std::numeric_limits<double>::quiet_NaN();
  double time_s = std::numeric_limits<double>::quiet_NaN();              // simulated time used
  long trials = 0, reflexes = 0, successes = 0, climbs = 0, turns = 0, falls = 0, lane_exits = 0, timeouts = 0;

  bool diverged() const { return outcome == "diverged"; }
  // Did not diverge, and converged by its outcome (or, in records of other writers, its flag).
  bool hasConverged() const { return !diverged() && (outcome == "converged" || converged); }
  // Ended by the learner itself, not by its simulated-time budget: converged (looked at
  // before the budget in every period) or diverged. A run is determined by its seed and
  // parameters and the budget only ends it, so such a record is the one a run with any
  // larger budget writes too; a not-converged one used its budget up (sim/Learning.cpp), and
  // anything else is not known to be (amos merge --time-limit runs both again).
  bool endedBeforeBudget() const { return outcome == "converged" || outcome == "diverged"; }

  // Sets these fields in `record` (a NaN convergence time as null).
  void writeTo(nlohmann::json& record) const;
  // Read tolerantly (records/JsonFields.h): absent or mistyped fields keep their defaults
  // (NaN, 0, "", false).
  static LearnRecord fromJson(const nlohmann::json& record);
};

}  // namespace amos::records
