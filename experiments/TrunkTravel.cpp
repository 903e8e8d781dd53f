#include "experiments/TrunkTravel.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace amos::app {

TrunkTravel trunkTravel(const std::string& path, double goal_m) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the emulator's log");
  std::string header, line;
  std::getline(in, header);
  std::vector<std::string> cols;
  std::stringstream hs(header);
  for (std::string c; std::getline(hs, c, ',');) cols.push_back(c);
  const auto ix = std::find(cols.begin(), cols.end(), "x_m") - cols.begin();
  const auto iy = std::find(cols.begin(), cols.end(), "y_m") - cols.begin();
  if (ix == static_cast<long>(cols.size()) || iy == static_cast<long>(cols.size()))
    throw std::runtime_error(path + ": no column x_m or y_m");
  TrunkTravel t;
  bool first = true;
  double x0 = 0, y0 = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> f;
    std::stringstream rs(line);
    for (std::string v; std::getline(rs, v, ',');) f.push_back(v);
    if (static_cast<long>(f.size()) <= std::max(ix, iy)) throw std::runtime_error(path + ": a short row");
    double x = 0, y = 0;
    try {
      x = std::stod(f[ix]), y = std::stod(f[iy]);
    } catch (const std::logic_error&) {  // stod: not a number, or out of range
      throw std::runtime_error(path + ": x_m or y_m is not a number: " + line);
    }
    if (first) x0 = x, y0 = y, first = false;
    t.distance_m = x - x0, t.lateral_m = y - y0;
    if (!t.reached) t.max_lateral_m = std::max(t.max_lateral_m, std::abs(t.lateral_m));
    t.reached = t.reached || t.distance_m >= goal_m;
  }
  if (first) throw std::runtime_error(path + ": the emulator logged no request");
  return t;
}

}  // namespace amos::app
