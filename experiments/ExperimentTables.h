// Aggregated tables of a results directory, computed from its records only (so `amos run`
// at the end and `amos merge` produce the same files): tables/*.csv (+ .md), and for the
// weights experiment weights.json.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/Experiment.h"
#include "experiments/Weights.h"

namespace amos::app {

// The learned-weights table of weights (or complex/convergence) records: one cell per
// (h, c) in the configuration's order, cells without records left out.
WeightsTable weightsFromRecords(const ExperimentConfig& cfg, const std::vector<nlohmann::json>& records);

// The files of the tables (relative path, content): tables/*.csv, *.md, and weights.json for
// "weights". Records may be damaged (fields absent or of another type): such values are left
// empty; a weights table that its reader would refuse throws std::runtime_error.
std::vector<std::pair<std::string, std::string>> tableFiles(const ExperimentConfig& cfg,
                                                            const std::vector<nlohmann::json>& records);

// Writes DIR/tables/... (and DIR/weights.json for "weights"); returns the paths written
// (relative to dir).
std::vector<std::string> writeTables(const std::string& dir, const ExperimentConfig& cfg,
                                     const std::vector<nlohmann::json>& records);

}  // namespace amos::app
