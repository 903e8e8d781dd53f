#include "experiments/TrunkTravel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plot/SeriesCsv.h"

namespace amos::app {

TrunkTravel trunkTravel(const std::string& path, double goal_m) {
  // readCsv: file:line errors for a bad row; a last line cut off by a killed emulator is skipped.
  const reports::CsvTable log = reports::readCsv(path);
  const int ix = log.index("x_m"), iy = log.index("y_m");
  if (log.rows.empty()) throw std::runtime_error(path + ": the emulator logged no request");
  TrunkTravel t;
  const double x0 = log.rows.front()[ix], y0 = log.rows.front()[iy];
  for (std::size_t r = 0; r < log.rows.size(); ++r) {
    const double x = log.rows[r][ix], y = log.rows[r][iy];
    if (!std::isfinite(x) || !std::isfinite(y))  // (row 0 gives x0, y0: checked here first)
      throw std::runtime_error(path + ":" + std::to_string(log.lines[r]) + ": x_m or y_m is not a finite number");
    t.distance_m = x - x0, t.lateral_m = y - y0;
    if (!t.reached) t.max_lateral_m = std::max(t.max_lateral_m, std::abs(t.lateral_m));
    t.reached = t.reached || t.distance_m >= goal_m;
  }
  return t;
}

}  // namespace amos::app
