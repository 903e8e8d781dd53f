// The real robot's measured supply current against the model's prediction (amos validate --out).
#include "reports/sections/Builders.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "common/Plural.h"
#include "plot/Gnuplot.h"
#include "reports/SectionKit.h"

namespace amos::reports {
namespace fs = std::filesystem;
using nlohmann::json;

// Measured vs predicted current (amos validate --out).
std::optional<Section> validationSection(const SectionInput& si) {
  const Inputs& in = si.in;
  Bundle& b = si.b;
  Section s{"validation", "Real robot: measured vs predicted current", "", "", {}, {}, {}, {}, {}, {}};
  if (in.validations.empty()) {
    s.notice = "no validation (amos validate --out) among the inputs";
    return s;
  }
  const ValidationOutput& v = in.validations.front();
  const CsvTable t = readCsv(v.dir + "/validation.csv", {"phase"});
  if (!t.skipped_partial.empty()) s.remarks.push_back(t.skipped_partial);
  t.index("t_s"), t.index("measured_a"), t.index("predicted_a");
  std::vector<std::vector<std::string>> rows;
  for (std::size_t i = 0; i < t.rows.size(); ++i)
    rows.push_back({num(t.at(i, "t_s"), "%.6g"), num(t.at(i, "measured_a"), "%.6g"), num(t.at(i, "predicted_a"), "%.6g")});
  const json& j = v.summary;
  auto m = [&](const char* k) { return firstNumber(j, {{"overall", k}}); };
  Table tab{{"phase", "records", "measured mean [A]", "predicted mean [A]", "bias [A]", "RMSE [A]", "correlation",
             "energy difference"},
            {}};
  auto metricRow = [&](const std::string& name, const json& e) {
    auto f = [&](const char* k, const char* fmt) { return e.contains(k) && e[k].is_number() ? num(e[k].get<double>(), fmt) : "–"; };
    tab.rows.push_back({name, f("n", "%.0f"), f("measured_mean_a", "%.3f"), f("predicted_mean_a", "%.3f"), f("bias_a", "%.3f"),
                        f("rmse_a", "%.3f"), f("correlation", "%.3f"),
                        e.contains("energy_diff_pct") && e["energy_diff_pct"].is_number()
                            ? num(e["energy_diff_pct"].get<double>(), "%.1f") + " %"
                            : "–"});
  };
  if (j.contains("overall") && j["overall"].is_object()) metricRow("all", j["overall"]);
  if (j.contains("phases") && j["phases"].is_array())
    for (const json& p : j["phases"])
      if (p.is_object()) metricRow(p.contains("phase") && p["phase"].is_string() ? p["phase"].get<std::string>() : "?", p);
  std::ostringstream g;
  std::string errs;
  for (const auto& [k, label, unit] : std::vector<std::tuple<const char*, const char*, const char*>>{
           {"rmse_a", "RMSE", " A"}, {"bias_a", "bias", " A"}, {"correlation", "r", ""}, {"energy_diff_pct", "energy", " %"}})
    if (std::isfinite(m(k))) errs += (errs.empty() ? ": " : ", ") + std::string(label) + " " + num(m(k), "%.3g") + unit;
  const std::string nVal = "n = " + amos::plural(rows.size(), "sample") + " of one log";
  g << "set title \"Supply current, measured (ZAP 25) and predicted (model)" << gpString(errs) << "\\n" << gpString(nVal)
    << "\" noenhanced\n"
    << "set xlabel \"time [s]\"\nset ylabel \"current [A]\"\nset key outside top center horizontal\n"
    << "plot \"validation.csv\" using 1:2 with lines lt 1 lw 1.5 title \"measured\", \"\" using 1:3 with lines lt 2 lw 1.5 title \"predicted\"\n";
  s.figures.push_back(b.figure("validation", "Measured vs predicted current", "",
                               {{"validation.csv", csvText({"t_s", "measured_a", "predicted_a"}, rows)}}, kDoubleColumnPx, 560, g.str()));
  s.remarks.push_back("Runs: " + nVal + ".");
  s.sentence = "The robot log " +
               (j.contains("log") && j["log"].is_string() ? fs::path(j["log"].get<std::string>()).filename().string() : v.dir) +
               ": the supply current the robot measured against the model's prediction for the same commands (method " +
               (j.contains("method") && j["method"].is_string() ? j["method"].get<std::string>() : "?") +
               "), with the error figures overall and per gait phase.";
  s.tables.push_back(tab);
  return s;
}

}  // namespace amos::reports
