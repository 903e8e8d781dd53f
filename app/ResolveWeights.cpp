#include "app/ResolveWeights.h"

#include <stdexcept>

#include "app/Cli.h"
#include "experiments/ResultsStore.h"

namespace amos::app {

ResolvedWeights resolveWeights(const std::optional<std::string>& given, const std::string& experiment_weights_file,
                               const std::function<std::string(const std::string&)>& missing,
                               const std::string& load_prefix) {
  ResolvedWeights r;
  r.path = given ? *given : !experiment_weights_file.empty() ? experiment_weights_file : defaultWeightsPath();
  if (!fileExists(r.path)) throw UsageError(missing(r.path));
  try {
    r.table = loadWeights(r.path);
  } catch (const std::runtime_error& e) {
    throw UsageError(load_prefix + e.what());
  }
  return r;
}

}  // namespace amos::app
