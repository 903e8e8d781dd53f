// Manifest and configuration checks shared by `amos run` and `amos merge`.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "experiments/Experiment.h"
#include "experiments/ManifestConfig.h"  // configHashOf, configDifferences, storedConfig

namespace amos::app {

// Hash of everything that determines the records: the configuration (without where the
// weights table was found, but with its fingerprint) and the robot and electrical data files.
std::string configHash(const ExperimentConfig& cfg, const std::string& description_path,
                       const std::string& electrical_path);

// The manifest's "physics": the integrator and the step the experiment's runs take (its
// control rate's period split by the description's max_step_s), so that results made at
// different steps stay told apart.
nlohmann::json physicsJson(const ExperimentConfig& cfg, const std::string& description_path);

// Issue #34: throws UsageError when this build (-dirty: uncommitted changes) would write `out`
// under the repository's results/ and `allow` (--allow-dirty) is not given; true when it
// does so because of `allow` (the manifest records "dirty_build": true).
bool dirtyBuildAllowed(const std::string& command, const std::string& out, bool allow);

nlohmann::json newManifest(const ExperimentConfig& cfg, const std::string& hash, const std::string& description_path,
                           const std::string& electrical_path, size_t runs_total, const std::vector<RunSpec>& slice,
                           const std::string& shard, const std::vector<std::string>& args, const std::string& started);

// Throws UsageError unless `manifest` (of an existing results directory) was made with
// this configuration hash and shard; names the fields that differ. A manifest whose config
// is not the one of its own hash is refused first (std::runtime_error, storedConfig).
void checkResumable(const nlohmann::json& manifest, const ExperimentConfig& cfg, const std::string& hash,
                    const std::string& shard, const std::string& dir);

// The checks of an --out directory before a run (and by --list, which must refuse what a
// run refuses): its manifest, when there is one, must be resumable with this configuration
// and shard, and its records runs of the slice. Records without a manifest are refused
// (UsageError), and so is a directory with anything in it but what a run begins with (.lock,
// an empty records.jsonl): one that is not amos's. Returns the manifest, or nothing for a
// new or empty directory. Writes nothing.
std::optional<nlohmann::json> checkResultsDir(const std::string& dir, const ExperimentConfig& cfg,
                                              const std::string& hash, const std::string& shard,
                                              const std::vector<RunSpec>& slice);
// Its manifest part alone (resumable, or no records without one), for the check under the
// lock: amos run then reads the records itself and refuses foreign keys as it does so.
std::optional<nlohmann::json> checkResultsManifest(const std::string& dir, const ExperimentConfig& cfg,
                                                   const std::string& hash, const std::string& shard);

}  // namespace amos::app
