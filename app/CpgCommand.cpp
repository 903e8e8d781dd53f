// amos cpg: the study's Fig. 6B — the CPG's frequency against its one parameter c, from
// the controller alone (control/CpgRhythm.h; no robot, no noise, so one run per c is the
// whole measurement). The rhythm is counted in control steps and given in Hz at both loops
// of the study: the original simulation's 10 Hz and the real robot's 27 Hz serial loop.
// Writes DIR/cpg_rhythm.json and DIR/cpg_rhythm.csv (atomically); `amos report DIR` draws it.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "records/AtomicFile.h"
#include "app/Cli.h"
#include "records/FileSystem.h"
#include "experiments/ResultsStore.h"
#include "control/Cpg.h"
#include "control/CpgRhythm.h"

namespace amos::app {
namespace {

int cpgCommand(const std::vector<std::string>& args);
const CommandRegistration reg{"cpg", "Fig. 6B: the CPG's frequency against c (controller alone)", cpgCommand};

constexpr double kRatesHz[] = {10.0, 27.0};  // the original simulation's loop, the real robot's

int cpgCommand(const std::vector<std::string>& args) {
  po::options_description o("cpg options");
  o.add_options()
      ("out", po::value<std::string>(), "output directory (required) for cpg_rhythm.json and cpg_rhythm.csv")
      ("c-step", po::value<double>()->default_value(0.005, "0.005"), "spacing of the c grid, from c-step up to 0.19 (0.005 puts the six gaits on it)")
      ("settle-steps", po::value<int>()->default_value(2000), "CPG steps dropped before measuring (the transient onto the limit cycle)")
      ("cycles", po::value<int>()->default_value(20), "periods measured per c")
      ("json", "print the result as one JSON object on the last stdout line");
  po::variables_map vm;
  if (!parseOptions("cpg", "--out DIR [options]", o, args, vm,
                    "\nFor every c on the grid the SO(2) oscillator (w11 = w22 = 1.4, w12 = -w21 = 0.18 + c) is stepped\n"
                    "from its start state; after the settle steps the periods between upward zero crossings of its\n"
                    "first output are measured. Frequency [Hz] = control rate / period [steps], at 10 and 27 Hz.\n"))
    return 0;
  if (!vm.count("out")) throw UsageError("cpg: --out DIR is required");
  const double step = vm["c-step"].as<double>();
  const int settle = vm["settle-steps"].as<int>(), cycles = vm["cycles"].as<int>();
  if (!(step >= 0.001 && step <= control::kMaxC))
    throw UsageError("cpg: --c-step must be in [0.001, 0.19]");
  if (settle < 0 || settle > 1000000) throw UsageError("cpg: --settle-steps must be in [0, 1000000]");
  if (cycles < 2 || cycles > 1000) throw UsageError("cpg: --cycles must be in [2, 1000]");
  const std::string out = vm["out"].as<std::string>();
  records::makeDirectories(out);

  nlohmann::json rows = nlohmann::json::array();
  std::ostringstream csv;
  csv << std::setprecision(10) << "c,period_steps,period_sd_steps,amplitude,frequency_loop10_hz,frequency_loop27_hz\n";
  const int n = static_cast<int>(std::floor(control::kMaxC / step + 1e-9));
  for (int k = 1; k <= n; ++k) {
    const double c = std::round(k * step * 1e6) / 1e6;  // 0.03, not 0.030000000000000002
    const control::CpgRhythm r = control::measureCpgRhythm(c, settle, cycles);
    rows.push_back({{"c", c},
                    {"period_steps", r.period_steps},
                    {"period_sd_steps", r.period_sd_steps},
                    {"amplitude", r.amplitude},
                    {"frequency_hz", {r.frequencyHz(kRatesHz[0]), r.frequencyHz(kRatesHz[1])}}});
    csv << c << ',' << r.period_steps << ',' << r.period_sd_steps << ',' << r.amplitude << ','
        << r.frequencyHz(kRatesHz[0]) << ',' << r.frequencyHz(kRatesHz[1]) << '\n';
  }
  const nlohmann::json doc = {{"format", "amos-cpg-rhythm/1"},
                              {"what", "CPG frequency against c (Fig. 6B), from the controller alone"},
                              {"version", versionString()},
                              {"date_utc", utcNow()},
                              {"settle_steps", settle},
                              {"cycles", cycles},
                              {"c_step", step},
                              {"control_rates_hz", {kRatesHz[0], kRatesHz[1]}},
                              {"rows", rows}};
  records::writeFileAtomic(out + "/cpg_rhythm.csv", csv.str());
  records::writeFileAtomic(out + "/cpg_rhythm.json", doc.dump(2) + "\n");
  std::ostream& human = vm.count("json") ? std::cerr : std::cout;
  const nlohmann::json& lo = rows.front();
  const nlohmann::json& hi = rows.back();
  human << std::fixed << std::setprecision(3) << "cpg: " << rows.size() << " values of c from " << lo["c"].get<double>()
        << " to " << hi["c"].get<double>() << ": " << lo["frequency_hz"][0].get<double>() << " to "
        << hi["frequency_hz"][0].get<double>() << " Hz at 10 Hz, " << lo["frequency_hz"][1].get<double>() << " to "
        << hi["frequency_hz"][1].get<double>() << " Hz at 27 Hz; wrote " << out << "/cpg_rhythm.json\n";
  if (vm.count("json")) std::cout << doc.dump() << "\n";
  return 0;
}

}  // namespace
}  // namespace amos::app
