// Experiment files (app::loadExperiment on data/experiments/NAME.json or --experiment-file),
// with and without their "quick" block, then the checks and the grid of runs of amos run.
// Accepted configurations survive the round trip through the manifest (toJson, fromJson).
#include <set>

#include "experiments/Experiment.h"
#include "tests/fuzz/FuzzUtil.h"
#include "tests/fuzz/GridBound.h"

using namespace amos;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fuzz::writeScratch(data, size, ".json");
  for (bool quick : {false, true}) {
    app::ExperimentConfig cfg;
    const auto loaded = fuzz::loadOrRefused(path, [&] { return app::loadExperiment(path, quick); });  // and field
    if (!loaded) continue;
    cfg = *loaded;
    try {
      app::validate(cfg);
    } catch (const std::invalid_argument& e) {
      AMOS_FUZZ_CHECK(std::string(e.what()).find(": ") != std::string::npos);  // "field: why"
      continue;
    }
    const app::ExperimentConfig back = app::ExperimentConfig::fromJson(cfg.toJson(), "manifest");
    AMOS_FUZZ_CHECK(back.hash() == cfg.hash());
    (void)cfg.kind();
    (void)cfg.needsWeights();
    if (fuzz::gridBound(cfg) > 20000) continue;  // valid, but slow to enumerate here
    std::vector<app::RunSpec> runs;
    try {
      runs = app::makeRuns(cfg, 0.1);
    } catch (const std::invalid_argument&) {
      continue;
    }
    std::set<std::string> keys;
    for (const app::RunSpec& r : runs) {
      AMOS_FUZZ_CHECK(keys.insert(r.key).second);  // keys are unique
      AMOS_FUZZ_CHECK(r.seed >= 1 && r.seed <= 2147483647ull);
    }
    std::size_t total = 0;
    for (int k = 0; k < 3; ++k) total += app::shardOf(runs, k, 3).size();
    AMOS_FUZZ_CHECK(total == runs.size());
  }
  return 0;
}
