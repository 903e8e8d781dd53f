// Which learned-weights table a command uses, once for `amos run` and `amos energy-study`:
// --weights FILE, else the experiment file's weights_file, else data/learned_weights.json;
// it must exist and load. Each command keeps its own wording of the two refusals.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "experiments/Weights.h"

namespace amos::app {

struct ResolvedWeights {
  std::string path;
  WeightsTable table;
};

// Throws UsageError(missing(path)) when the chosen file does not exist, and
// UsageError(load_prefix + what) when it does not load.
ResolvedWeights resolveWeights(const std::optional<std::string>& given, const std::string& experiment_weights_file,
                               const std::function<std::string(const std::string& path)>& missing,
                               const std::string& load_prefix);

}  // namespace amos::app
