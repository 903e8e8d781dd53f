// The learned-weights table rho1*(h, c) (docs/results.md "weights.json"): written by
// `amos run weights`, read by `amos trial --bjc ico` (default rho1), `amos run heatmap`,
// `energy` and `transfer`. Lookup interpolates linearly in the obstacle height h and the
// CPG parameter c between stored cells; outside the stored range the nearest value is
// used (clamped per axis).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace amos::app {

struct WeightsCell {
  double h_m = 0;
  double c = 0;
  std::string gait;              // gait name, or "" for a c not named by a gait
  int n = 0;                     // convergence runs in the cell (diverged ones included)
  int n_converged = 0;
  double mean = 0, sd = 0;       // rho1* over the runs of `basis`; sd NaN (null) for fewer
                                 // than two runs (records/LearnAggregate.h)
  std::string basis = "converged";  // converged: over the converged runs; all: none converged,
                                    // over every run that did not diverge
  double converged_fraction = 0;
  std::optional<double> convergence_time_mean_s, convergence_time_sd_s;  // converged runs only
};

// What a table's convergence times are: "declared" (when convergence was declared, rho1's
// last change + the criterion; written since issue 29) or "last-change" (tables before it,
// which have no "convergence_time" field).
inline constexpr const char* kDeclaredTimes = "declared";
inline constexpr const char* kLastChangeTimes = "last-change";

struct WeightsTable {
  double mu = 0.01;
  std::string convergence_time = kDeclaredTimes;  // kDeclaredTimes | kLastChangeTimes
  std::string harness = "fresh";  // the harness its learning runs had (absent: fresh, before issue 29)
  std::vector<WeightsCell> cells;
  std::string source;  // where it was read from (not stored)

  // rho1 at (h, c): linear in c within each stored height row (clamped to the row's c
  // range), then linear in h between the two rows around h (clamped). Throws
  // std::runtime_error if the table has no cells.
  double lookup(double h_m, double c) const;
  // "" when (h, c) lies within the stored cells' ranges of h and c, within the c range of
  // the rows around h, and those rows hold every c of the table between their two c values
  // around c; else why lookup() does not give what the full grid would ("outside the
  // table's cells, h 0.11..0.11 m, c 0.03..0.03", "the table's row h = 0.08 m holds c
  // 0.03..0.03 only", "the table's row h = 0.08 m lacks c 0.06 (it interpolates between c
  // 0.03 and 0.18)"). Also "" for a point that needs no cell (see needsCell).
  std::string outsideCells(double h_m, double c) const;
  // Without an obstacle (h <= 0) there is no climb for a cell to match: nothing to warn of
  // (rho1 still scales the US input there, whatever the table gives).
  static bool needsCell(double h_m) { return h_m > 0; }

  // Of the distinct points (h, c) that need a cell, how many outsideCells names, and the
  // first one with its reason ("h = 0.08 m, c = 0.18: ...").
  struct Coverage {
    size_t points = 0, uncovered = 0;
    std::string first;
  };
  Coverage coverage(const std::vector<std::pair<double, double>>& points) const;

  nlohmann::json toJson() const;
  static WeightsTable fromJson(const nlohmann::json& j, const std::string& source);
};

// What a rho1 source text adds after outsideCells' reason: the lookup's fallback.
inline constexpr const char* kUncoveredNote = ": the nearest cells' values";

// Reads and validates a table (format "amos-weights-1"); errors name the file and field.
WeightsTable loadWeights(const std::string& path);
void saveWeights(const std::string& path, const WeightsTable& t);  // atomically

// data/learned_weights.json (in model::dataDir(), so AMOS_DATA_DIR moves it too).
std::string defaultWeightsPath();

// The obstacle height of a spec for the table's lookup [m]: world::lookupHeight (the kind's
// height keys in world/'s table: hetero the higher half, the others h, none 0).
// Throws std::invalid_argument for a spec without a height.
double obstacleHeight(const std::string& spec);

}  // namespace amos::app

namespace amos::control {
struct ControllerConfig;
}

namespace amos::app {

// The default rho1 of a trial with --bjc ico and neither --rho1 nor --rho1-file: the
// table `weights_file` (or, when empty, data/learned_weights.json if it exists) at the
// obstacle's height and the configuration's c. Sets cfg.rho1_initial and returns where the
// value came from ("0 (no learned-weights table at ...)" when there is none; outsideCells'
// reason in parentheses when the table does not cover the point, and in *uncovered if given).
// A given weights_file that cannot be read, or an obstacle without a height, throws
// std::runtime_error.
std::string applyDefaultRho1(control::ControllerConfig& cfg, const std::string& weights_file,
                             const std::string& obstacle, std::string* uncovered = nullptr);

}  // namespace amos::app
