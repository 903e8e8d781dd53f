// The results reader of amos run / merge (app::readRecords on records.jsonl), then what they
// compute from the records: the tables (app::tableFiles) of every kind of experiment and the
// learned-weights table of "weights".
#include <cmath>

#include "experiments/Experiment.h"
#include "experiments/ExperimentTables.h"
#include "experiments/ResultsStore.h"
#include "experiments/Weights.h"
#include "tests/fuzz/FuzzUtil.h"

using namespace amos;
using nlohmann::json;

namespace {

// One small configuration per table layout: learn by height (weights, convergence), learn by
// obstacle (complex), heatmap, energy, transfer.
const std::vector<app::ExperimentConfig>& configs() {
  static const std::vector<app::ExperimentConfig> all = [] {
    std::vector<app::ExperimentConfig> v;
    app::ExperimentConfig base;
    base.heights_m = {0.05, 0.08};
    base.gaits = {"wave", "0.05"};
    base.obstacle = "step:h={h},d={d}";
    base.trials = 2;
    for (const char* e : {"weights", "convergence", "heatmap", "transfer"}) {
      app::ExperimentConfig c = base;
      c.experiment = e;
      if (c.experiment == "heatmap") c.configs = {"learned", "learned-x5", "off"};
      v.push_back(c);
    }
    for (const char* e : {"complex", "energy"}) {
      app::ExperimentConfig c = base;
      c.experiment = e;
      c.obstacles = {{"none", "none", {1}}, {"step8", "step:h=0.08,d={d}", {}}};
      c.omegas = {0.1, 1};
      v.push_back(c);
    }
    for (const app::ExperimentConfig& c : v) app::validate(c);
    return v;
  }();
  return all;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fuzz::writeScratch(data, size, ".jsonl");
  const auto loaded = fuzz::loadOrRefused(path + ":", [&] { return app::readRecords(path, false); });  // and line
  if (!loaded) return 0;
  const app::RecordsFile& rf = *loaded;
  AMOS_FUZZ_CHECK(rf.had_partial_line == (size > 0 && data[size - 1] != '\n'));
  for (const json& r : rf.records) {
    AMOS_FUZZ_CHECK(r.is_object() && r["key"].is_string() && !r["key"].get<std::string>().empty());
    AMOS_FUZZ_CHECK(!r.contains("params") || r["params"].is_object());
  }
  for (const app::ExperimentConfig& cfg : configs()) {
    std::vector<std::pair<std::string, std::string>> files;
    try {
      files = app::tableFiles(cfg, rf.records);
    } catch (const std::runtime_error& e) {  // records that make no learned-weights table
      AMOS_FUZZ_CHECK(cfg.experiment == "weights" && std::string(e.what()).rfind("records of ", 0) == 0);
      continue;
    }
    AMOS_FUZZ_CHECK(!files.empty());
    for (const auto& [rel, text] : files) {
      if (rel != "weights.json") continue;
      const json j = json::parse(text);
      if (j["cells"].empty()) continue;  // no cell had a usable run: trials refuse it, naming it
      const app::WeightsTable t = app::WeightsTable::fromJson(j, "weights.json");  // what trials read
      (void)t.lookup(0.06, 0.04);
    }
  }
  return 0;
}
