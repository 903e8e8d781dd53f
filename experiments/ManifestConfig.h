// The configuration a results directory's manifest stores, and the hash that stands for it
// (config_hash). `amos run` (resume) and `amos merge` compare directories by their hash and
// then use the stored config: both are checked against each other first (issue 33, class 10),
// as an edited config under an unchanged hash would run (or merge) as one configuration and
// be recorded as another.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "experiments/Experiment.h"

namespace amos::app {

// Hash of everything that determines the records: the configuration (without where the
// weights table was found, but with its fingerprint) and the robot and electrical data files'
// fingerprints (a manifest's data.description/electrical.fnv1a).
std::string configHashOf(const ExperimentConfig& cfg, const std::string& description_fnv1a,
                         const std::string& electrical_fnv1a);

// "a: 1 vs 2; b: ..." for the top-level fields of two configuration objects that differ
// (weights_file, where the table was found, aside).
std::string configDifferences(const nlohmann::json& a, const nlohmann::json& b);

// The manifest's config (of the manifest file PATH, read by readManifest), read strictly,
// validated, and checked to give its config_hash with its data fingerprints. Throws
// std::runtime_error naming PATH: a field that does not read (PATH: config.FIELD: ...), an
// invalid value (PATH: config: FIELD: ...), or a config that is not the one of the hash. HASHED, when given, is a manifest (or {"config": ...}) known to have
// that hash: the message then names the fields that differ from it.
ExperimentConfig storedConfig(const nlohmann::json& manifest, const std::string& path,
                              const nlohmann::json* hashed = nullptr);

}  // namespace amos::app
