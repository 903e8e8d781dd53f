#include "experiments/Weights.h"
#include "common/ParseJson.h"
#include "common/ReadFile.h"
#include "control/Controller.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "records/AtomicFile.h"
#include "model/Description.h"
#include "world/Gaits.h"
#include "world/Obstacles.h"
#include "experiments/Experiment.h"

namespace amos::app {
namespace {

constexpr const char* kFormat = "amos-weights-1";

// Linear interpolation in sorted (x, y) points, clamped at the ends.
double interp(const std::vector<std::pair<double, double>>& pts, double x) {
  if (x <= pts.front().first) return pts.front().second;
  if (x >= pts.back().first) return pts.back().second;
  for (size_t i = 1; i < pts.size(); ++i)
    if (x <= pts[i].first) {
      const auto& [x0, y0] = pts[i - 1];
      const auto& [x1, y1] = pts[i];
      return x1 == x0 ? y1 : y0 + (y1 - y0) * (x - x0) / (x1 - x0);
    }
  return pts.back().second;
}

double number(const nlohmann::json& cell, const char* key, const std::string& where, bool required = true,
              double fallback = 0) {
  if (!cell.contains(key) || cell[key].is_null()) {
    if (required) throw std::runtime_error(where + "." + key + ": missing");
    return fallback;
  }
  if (!cell[key].is_number()) throw std::runtime_error(where + "." + key + ": expected a number");
  const double v = cell[key].get<double>();
  if (!std::isfinite(v)) throw std::runtime_error(where + "." + key + ": not finite");
  return v;
}

// A count: a whole number in [0, 1e9] (not cast from any double).
int count(const nlohmann::json& cell, const char* key, const std::string& where) {
  const double v = number(cell, key, where, false);
  if (!(v >= 0 && v <= 1e9) || v != std::floor(v)) throw std::runtime_error(where + "." + key + ": must be a whole number >= 0");
  return static_cast<int>(v);
}

// A text field: absent or null gives the fallback; any other type is an error.
std::string text(const nlohmann::json& cell, const char* key, const std::string& where, const std::string& fallback = "") {
  if (!cell.contains(key) || cell[key].is_null()) return fallback;
  if (!cell[key].is_string()) throw std::runtime_error(where + "." + key + ": expected a string");
  return cell[key].get<std::string>();
}

// What a cell says must hold together (issue 33, class 14): its gait is the gait of its c,
// its counts and fraction agree, its spreads and times are possible.
void checkCell(const WeightsCell& c, bool has_fraction, const std::string& where) {
  if (!c.gait.empty()) {
    const world::Gait* g = world::findGait(c.gait);
    if (!g) throw std::runtime_error(where + ".gait: unknown gait \"" + c.gait + "\" (" + world::gaitNames(", ") + ")");
    if (std::fabs(g->c - c.c) > 1e-9)
      throw std::runtime_error(where + ".gait: \"" + c.gait + "\" is c = " + formatNumber(g->c) + ", but the cell's c is " +
                               formatNumber(c.c));
  }
  if (c.basis != "converged" && c.basis != "all")
    throw std::runtime_error(where + ".basis: must be \"converged\" or \"all\", got \"" + c.basis + "\"");
  if (c.n_converged > c.n)
    throw std::runtime_error(where + ".n_converged: " + std::to_string(c.n_converged) + " converged runs of n = " +
                             std::to_string(c.n) + " (at most n)");
  if (!(c.converged_fraction >= 0 && c.converged_fraction <= 1))
    throw std::runtime_error(where + ".converged_fraction: must be in [0, 1]");
  if (has_fraction && c.n > 0 && std::fabs(c.converged_fraction - double(c.n_converged) / c.n) > 1e-6)
    throw std::runtime_error(where + ".converged_fraction: " + formatNumber(c.converged_fraction) + " is not n_converged/n = " +
                             std::to_string(c.n_converged) + "/" + std::to_string(c.n));
  if (c.sd < 0) throw std::runtime_error(where + ".sd: must be >= 0");  // NaN (null) is allowed: fewer than two runs
  for (const auto& [key, v] : {std::pair<const char*, const std::optional<double>&>{"convergence_time_mean_s", c.convergence_time_mean_s},
                               {"convergence_time_sd_s", c.convergence_time_sd_s}})
    if (v && !(*v >= 0 && *v <= 1e9)) throw std::runtime_error(where + "." + key + ": must be in [0, 1e9] s");
}

}  // namespace

double WeightsTable::lookup(double h_m, double c) const {
  if (cells.empty()) throw std::runtime_error((source.empty() ? "weights table" : source) + ": no cells");
  std::map<double, std::vector<std::pair<double, double>>> rows;  // h -> (c, mean)
  for (const WeightsCell& cell : cells) rows[cell.h_m].push_back({cell.c, cell.mean});
  std::vector<std::pair<double, double>> byH;
  for (auto& [h, pts] : rows) {
    std::sort(pts.begin(), pts.end());
    byH.push_back({h, interp(pts, c)});
  }
  return interp(byH, h_m);
}

nlohmann::json WeightsTable::toJson() const {
  nlohmann::json cs = nlohmann::json::array();
  for (const WeightsCell& c : cells) {
    auto opt = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); };
    cs.push_back({{"h_m", c.h_m},
                  {"c", c.c},
                  {"gait", c.gait},
                  {"n", c.n},
                  {"n_converged", c.n_converged},
                  {"mean", c.mean},
                  {"sd", std::isfinite(c.sd) ? nlohmann::json(c.sd) : nlohmann::json(nullptr)},
                  {"basis", c.basis},
                  {"converged_fraction", c.converged_fraction},
                  {"convergence_time_mean_s", opt(c.convergence_time_mean_s)},
                  {"convergence_time_sd_s", opt(c.convergence_time_sd_s)}});
  }
  return {{"format", kFormat}, {"mu", mu}, {"convergence_time", convergence_time}, {"harness", harness}, {"cells", cs}};
}

WeightsTable WeightsTable::fromJson(const nlohmann::json& j, const std::string& source) {
  WeightsTable t;
  t.source = source;
  if (!j.is_object()) throw std::runtime_error(source + ": expected a JSON object");
  if (!j.contains("format") || j["format"] != kFormat)
    throw std::runtime_error(source + ": format must be \"" + kFormat + "\"");
  t.mu = number(j, "mu", source);
  t.convergence_time = j.contains("convergence_time") ? text(j, "convergence_time", source) : kLastChangeTimes;
  t.harness = j.contains("harness") ? text(j, "harness", source) : "fresh";
  try {
    control::harnessByName(t.harness);
  } catch (const std::invalid_argument&) {
    throw std::runtime_error(source + ": harness: must be \"fresh\" or \"original\", got \"" + t.harness + "\"");
  }
  if (t.convergence_time != kDeclaredTimes && t.convergence_time != kLastChangeTimes)
    throw std::runtime_error(source + ": convergence_time: must be \"" + kDeclaredTimes + "\" or \"" + kLastChangeTimes +
                             "\", got \"" + t.convergence_time + "\"");
  if (!(t.mu >= 0 && t.mu <= 10)) throw std::runtime_error(source + ": mu: must be in [0, 10] (as --mu)");
  if (!j.contains("cells") || !j["cells"].is_array() || j["cells"].empty())
    throw std::runtime_error(source + ": cells must be a non-empty array");
  for (size_t i = 0; i < j["cells"].size(); ++i) {
    const nlohmann::json& cj = j["cells"][i];
    const std::string where = source + ": cells[" + std::to_string(i) + "]";
    if (!cj.is_object()) throw std::runtime_error(where + ": expected an object");
    WeightsCell c;
    c.h_m = number(cj, "h_m", where);
    c.c = number(cj, "c", where);
    c.mean = number(cj, "mean", where);
    c.sd = number(cj, "sd", where, false, std::nan(""));  // null: undefined (fewer than two runs)
    c.n = count(cj, "n", where);
    c.n_converged = count(cj, "n_converged", where);
    c.converged_fraction = number(cj, "converged_fraction", where, false);
    c.gait = text(cj, "gait", where);
    c.basis = text(cj, "basis", where, "converged");
    if (cj.contains("convergence_time_mean_s") && !cj["convergence_time_mean_s"].is_null())
      c.convergence_time_mean_s = number(cj, "convergence_time_mean_s", where);
    if (cj.contains("convergence_time_sd_s") && !cj["convergence_time_sd_s"].is_null())
      c.convergence_time_sd_s = number(cj, "convergence_time_sd_s", where);
    if (!(c.h_m >= 0 && c.h_m <= 1)) throw std::runtime_error(where + ".h_m: must be in [0, 1] m");
    if (!(c.c > 0 && c.c <= 0.19)) throw std::runtime_error(where + ".c: must be in (0, 0.19]");
    if (!(c.mean >= 0 && c.mean <= 100)) throw std::runtime_error(where + ".mean: rho1 must be in [0, 100]");
    const bool has_fraction = cj.contains("converged_fraction") && !cj["converged_fraction"].is_null();
    checkCell(c, has_fraction, where);
    if (!has_fraction && c.n > 0) c.converged_fraction = double(c.n_converged) / c.n;  // as written back

    for (const WeightsCell& o : t.cells)
      if (o.h_m == c.h_m && o.c == c.c) throw std::runtime_error(where + ": a second cell for the same (h_m, c)");
    t.cells.push_back(c);
  }
  return t;
}

WeightsTable loadWeights(const std::string& path) {
  const std::string text = readFileLimited(path, kJsonFileLimit);
  nlohmann::json j;
  try {
    j = parseJson(text, path);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
  return WeightsTable::fromJson(j, path);
}

void saveWeights(const std::string& path, const WeightsTable& t) { records::writeFileAtomic(path, t.toJson().dump(2) + "\n"); }

std::string WeightsTable::outsideCells(double h_m, double c) const {
  if (!needsCell(h_m)) return "";
  if (cells.empty()) return "the table has no cells";
  std::map<double, std::set<double>> rows;  // h -> the row's c values
  std::set<double> allC;
  for (const WeightsCell& cell : cells) rows[cell.h_m].insert(cell.c), allC.insert(cell.c);
  const double tol = 1e-9, hLo = rows.begin()->first, hHi = rows.rbegin()->first, cLo = *allC.begin(),
               cHi = *allC.rbegin();
  std::ostringstream os;
  if (!(h_m >= hLo - tol && h_m <= hHi + tol && c >= cLo - tol && c <= cHi + tol)) {
    os << "outside the table's cells, h " << hLo << ".." << hHi << " m, c " << cLo << ".." << cHi;
    return os.str();
  }
  // Inside the ranges, a table with some gaits learned at some heights only (a grid being
  // filled) still clamps in c within the rows around h, or interpolates across a gait the
  // row lacks: name the row.
  auto above = rows.lower_bound(h_m - tol);
  if (above == rows.end()) --above;  // (the range check above keeps h within the rows; rounding aside)
  std::vector<decltype(above)> around = {above};
  if (above->first > h_m + tol && above != rows.begin()) around.push_back(std::prev(above));
  for (const auto& row : around) {
    const std::set<double>& cs = row->second;
    if (c < *cs.begin() - tol || c > *cs.rbegin() + tol) {
      os << "the table's row h = " << row->first << " m holds c " << *cs.begin() << ".." << *cs.rbegin() << " only";
      return os.str();
    }
    // The row's two c values around c (adjacent in the row), and a c of other rows strictly
    // between them. (The range check keeps hi off both ends; guarded against rounding at tol.)
    const auto hi = cs.lower_bound(c - tol);
    if (hi == cs.end() || hi == cs.begin() || std::abs(*hi - c) <= tol) continue;  // the row holds c itself
    const double lo = *std::prev(hi);
    if (const auto m = allC.upper_bound(lo + tol); m != allC.end() && *m < *hi - tol) {
      os << "the table's row h = " << row->first << " m lacks c " << *m << " (it interpolates between c " << lo
         << " and " << *hi << ")";
      return os.str();
    }
  }
  return "";
}

WeightsTable::Coverage WeightsTable::coverage(const std::vector<std::pair<double, double>>& points) const {
  Coverage cov;
  std::set<std::pair<double, double>> seen;
  for (const auto& [h, c] : points) {
    if (!needsCell(h) || !seen.insert({h, c}).second) continue;
    ++cov.points;
    if (const std::string why = outsideCells(h, c); !why.empty()) {
      if (cov.uncovered++ == 0) {
        std::ostringstream os;
        os << "h = " << h << " m, c = " << c << ": " << why;
        cov.first = os.str();
      }
    }
  }
  return cov;
}
std::string defaultWeightsPath() { return model::dataDir() + "/learned_weights.json"; }

double obstacleHeight(const std::string& spec) { return world::lookupHeight(spec); }

}  // namespace amos::app

#include "control/Controller.h"

namespace amos::app {

std::string applyDefaultRho1(control::ControllerConfig& cfg, const std::string& weights_file,
                             const std::string& obstacle, std::string* uncovered) {
  const std::string path = weights_file.empty() ? defaultWeightsPath() : weights_file;
  if (weights_file.empty()) {
    std::ifstream probe(path);
    if (!probe) return "0 (no learned-weights table at " + path + ")";
  }
  const WeightsTable t = loadWeights(path);
  double h = 0;
  try {
    h = obstacleHeight(obstacle);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("the learned-weights lookup needs the obstacle height: ") + e.what());
  }
  cfg.rho1_initial = t.lookup(h, cfg.c);
  std::ostringstream os;
  os << path << " at h = " << h << " m, c = " << cfg.c;
  if (const std::string outside = t.outsideCells(h, cfg.c); !outside.empty()) {
    os << " (" << outside << kUncoveredNote << ")";
    if (uncovered) *uncovered = outside;
  }
  return os.str();
}

}  // namespace amos::app
