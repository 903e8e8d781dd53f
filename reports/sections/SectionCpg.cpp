// Fig. 6B: CPG frequency against c from the controller alone (amos cpg --out).
#include "reports/sections/Builders.h"
#include "common/WholeNumber.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "common/Plural.h"
#include "plot/Gnuplot.h"
#include "reports/SectionKit.h"
#include "world/Gaits.h"

namespace amos::reports {
namespace fs = std::filesystem;
using nlohmann::json;

// Fig. 6B: the CPG's frequency against c (amos cpg), at the 10 Hz and 27 Hz loops, the six
// gaits marked and tabulated.
std::optional<Section> cpgSection(const SectionInput& si) {
  const Inputs& in = si.in;
  Bundle& b = si.b;
  Section s{"fig6b", "Fig. 6B: CPG frequency against c", "", "", {}, {}, {}, {}, {}, {}};
  if (in.cpgs.empty()) {
    s.notice = "no CPG rhythm (amos cpg --out) among the inputs";
    return s;
  }
  const CpgOutput& g = in.cpgs.front();
  const std::string file = g.dir + "/cpg_rhythm.json";
  std::vector<std::vector<std::string>> rows;
  struct Rhythm {
    double c, f10, f27, period;  // c, frequency at the 10 and 27 Hz loops [Hz], period [control steps]
  };
  std::map<std::string, Rhythm> at;  // num(c) (the gaits' c as the CSV writes it) -> its values
  for (std::size_t i = 0; i < g.doc["rows"].size(); ++i) {
    const json& r = g.doc["rows"][i];
    auto bad = [&](const std::string& what) { return InputError(file + ": rows[" + std::to_string(i) + "]: " + what); };
    if (!r.is_object()) throw bad("expected an object");
    for (const char* k : {"c", "period_steps", "period_sd_steps"})
      if (!r.contains(k) || !r[k].is_number()) throw bad(std::string("\"") + k + "\" must be a number");
    if (!r.contains("frequency_hz") || !r["frequency_hz"].is_array() || r["frequency_hz"].size() != 2 ||
        !r["frequency_hz"][0].is_number() || !r["frequency_hz"][1].is_number())
      throw bad("\"frequency_hz\" must be two numbers (at 10 and 27 Hz)");
    const Rhythm v{r["c"].get<double>(), r["frequency_hz"][0].get<double>(), r["frequency_hz"][1].get<double>(),
                   r["period_steps"].get<double>()};
    rows.push_back({num(v.c), num(v.f10, "%.6g"), num(v.f27, "%.6g"), num(v.period, "%.6g")});
    at[num(v.c)] = v;
  }
  Table tab{{"gait", "c", "period [control steps]", "f at 10 Hz [Hz]", "f at 27 Hz [Hz]"}, {}};
  std::vector<std::vector<std::string>> marks;
  for (const world::Gait& gait : world::gaits()) {
    const auto it = at.find(num(gait.c));
    if (it == at.end()) continue;
    const Rhythm& v = it->second;
    tab.rows.push_back({gait.name, num(v.c), num(v.period, "%.2f"), num(v.f10, "%.3f"), num(v.f27, "%.3f")});
    marks.push_back({num(v.c), num(v.f10, "%.6g"), num(v.f27, "%.6g"), gait.name});
  }
  const json& cy = g.doc.contains("cycles") ? g.doc["cycles"] : json();
  if (!amos::wholeNumber(cy) || *amos::wholeNumber(cy) < 2) throw InputError(file + ": \"cycles\" must be a whole number >= 2");
  if (g.doc.contains("control_rates_hz") && g.doc["control_rates_hz"] != json({10.0, 27.0}))
    throw InputError(file + ": \"control_rates_hz\" must be [10, 27] (the loops amos cpg measures at)");
  const long cycles = static_cast<long>(*amos::wholeNumber(cy));
  const std::string nText = "n = " + amos::plural(rows.size(), "value") + " of c, each the mean of " +
                            amos::plural(static_cast<std::size_t>(cycles), "period") + " (deterministic, no noise)";
  std::ostringstream p;
  p << "set title \"CPG frequency against c, from the controller alone\\n" << gpString(nText) << "\" noenhanced\n"
    << "set xlabel \"c\"\nset ylabel \"CPG frequency [Hz]\"\nset xrange [0:0.2]\nset yrange [0:*]\n"
    << "set key top left\n"
    << "plot \"fig6b.csv\" using 1:3 with lines lt 2 lw 2 title \"27 Hz loop (real robot)\", \\\n"
    << "     \"\" using 1:2 with lines lt 1 lw 2 title \"10 Hz loop (original simulation)\""
    << (marks.empty() ? "" : ", \\\n     \"fig6b_gaits.csv\" using 1:3 with points pt 7 ps 1.2 lt 2 notitle, \\\n"
                             "     \"\" using 1:2 with points pt 7 ps 1.2 lt 1 notitle, \\\n"
                             "     \"\" using 1:3:4 with labels left offset 0.6,-0.4 font \",12\" notitle")
    << "\n";
  std::vector<std::pair<std::string, std::string>> data = {
      {"fig6b.csv", csvText({"c", "frequency_loop10_hz", "frequency_loop27_hz", "period_steps"}, rows)}};
  if (!marks.empty()) data.push_back({"fig6b_gaits.csv", csvText({"c", "frequency_loop10_hz", "frequency_loop27_hz", "gait"}, marks)});
  s.figures.push_back(b.figure("fig6b", "Fig. 6B: CPG frequency against c", "", data, kDoubleColumnPx, 620, p.str()));
  s.sentence = "The SO(2) oscillator's frequency against its parameter c, measured on the controller alone (amos cpg, "
               "from " + g.dir + "): the same c gives a 2.7× faster rhythm on the real robot's 27 Hz loop than in the "
               "original 10 Hz simulation.";
  s.remarks.push_back("Runs: " + nText + ".");
  s.tables.push_back(tab);
  return s;
}

}  // namespace amos::reports
