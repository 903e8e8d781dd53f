// Success counts per (configuration, height, gait) of experiment "heatmap", computed once
// for Fig. 12 and the summary's highest height climbed.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "reports/Inputs.h"
#include "reports/sections/Builders.h"

namespace amos::reports {

struct HeatmapCell {
  int n = 0, ok = 0;  // trials, successes
};

struct HeatmapCells {
  std::map<std::string, std::map<std::pair<double, std::string>, HeatmapCell>> by;  // config -> (h_m, gait) -> cell
  std::vector<double> heights;       // h_m rounded to 10 µm, ascending
  std::vector<std::string> gaits;    // the study's order
  std::vector<std::string> configs;  // learned, learned-x5, off, then others
};

// Throws InputError for a record without height and gait.
HeatmapCells heatmapCells(const std::vector<const Record*>& recs);

}  // namespace amos::reports
