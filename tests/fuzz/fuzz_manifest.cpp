// The manifest reader of amos run (resume) and amos merge (app::readManifest on
// manifest.json), then what they do with an accepted manifest: the configuration in it
// (ExperimentConfig::fromJson, validate, the grid of runs), and the check that the config is
// the one of its config_hash (storedConfig).
#include "experiments/Experiment.h"
#include "experiments/ManifestConfig.h"
#include "experiments/ResultsStore.h"
#include "tests/fuzz/FuzzUtil.h"
#include "tests/fuzz/GridBound.h"

using namespace amos;
using nlohmann::json;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = fuzz::writeScratch(data, size, ".json");
  json m;
  auto read = fuzz::loadOrRefused(path + ":", [&] { return app::readManifest(path); });
  if (!read) return 0;
  m = std::move(*read);
  AMOS_FUZZ_CHECK(m.is_object() && m["experiment"].is_string() && m["config"].is_object());
  // What resume and merge make of it first (the config against its hash): refusals name the file.
  (void)fuzz::loadOrRefused(path + ":", [&] { return app::storedConfig(m, path); });
  const auto parsed =
      fuzz::loadOrRefused(path + ": config", [&] { return app::ExperimentConfig::fromJson(m["config"], path + ": config"); });
  if (!parsed) return 0;
  app::ExperimentConfig cfg = *parsed;
  try {
    app::validate(cfg);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  if (fuzz::gridBound(cfg) <= 20000) {  // (a grid of a million runs is valid, but slow to enumerate here)
    try {
      for (const app::RunSpec& r : app::makeRuns(cfg, 0.1)) AMOS_FUZZ_CHECK(!r.key.empty() && r.seed >= 1);
    } catch (const std::invalid_argument&) {
    }
  }
  return 0;
}
