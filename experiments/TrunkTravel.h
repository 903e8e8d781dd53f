// The trunk's path in `amos emulate`'s ground-truth log (its --log CSV, columns x_m and y_m):
// what experiment 5 (transfer) judges a run by, as the heatmap judges a trial: the goal
// distance reached without leaving the lane before.
#pragma once

#include <string>

namespace amos::app {

struct TrunkTravel {
  double distance_m = 0;     // x at the end minus x at the first request
  double lateral_m = 0;      // y at the end minus y at the first request
  double max_lateral_m = 0;  // largest |y - y0| until the goal was reached (over the whole log if never)
  bool reached = false;      // x - x0 reached goal_m at some request
};

// Throws std::runtime_error naming the file for a missing column, a short row or no rows.
TrunkTravel trunkTravel(const std::string& path, double goal_m);

}  // namespace amos::app
