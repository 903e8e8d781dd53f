#include "app/RunSupport.h"

#include "app/Cli.h"
#include "common/DataDir.h"
#include "common/Provenance.h"
#include "experiments/ResultsStore.h"
#include "experiments/Weights.h"
#include "model/Description.h"
#include "model/SimRobot.h"
#include "records/FileSystem.h"
#include "records/Hash.h"

#include <sys/stat.h>

#include <iostream>
#include <set>

namespace amos::app {

using nlohmann::json;

std::string configHash(const ExperimentConfig& cfg, const std::string& description_path,
                       const std::string& electrical_path) {
  return configHashOf(cfg, records::fileHash(description_path), records::fileHash(electrical_path));
}

json physicsJson(const ExperimentConfig& cfg, const std::string& description_path) {
  const model::Description d = model::loadDescription(description_path);
  return {{"integrator", model::kIntegrator},
          {"contact_normal", d.simulation.implicit_contact_normal ? "implicit" : "explicit"},
          {"max_step_s", d.simulation.max_step_s},
          {"step_s", model::physicsStep(1.0 / cfg.control_rate_hz, d.simulation.max_step_s)}};
}

bool dirtyBuildAllowed(const std::string& command, const std::string& out, bool allow) {
  const std::string why = amos::dirtyRefusal(command, gitCommit(), out, amos::repositoryResultsDir());
  if (why.empty()) return false;
  if (!allow) throw UsageError(why);
  std::cerr << "amos " << command << ": warning: writing into " << out << " from a build with uncommitted changes ("
            << gitCommit() << "), as --allow-dirty asks; the manifest says so\n";
  return true;
}

json newManifest(const ExperimentConfig& cfg, const std::string& hash, const std::string& description_path,
                 const std::string& electrical_path, size_t runs_total, const std::vector<RunSpec>& slice,
                 const std::string& shard, const std::vector<std::string>& args, const std::string& started) {
  json seeds = json::object();
  for (const RunSpec& r : slice) seeds[r.key] = r.seed;
  const std::string weightsPath = amos::recordedDataPath(cfg.weights_file);
  json config = cfg.toJson();
  config["weights_file"] = weightsPath;
  json command = json::array({"amos", "run"});
  for (const std::string& a : args) command.push_back(a);
  return {{"format", "amos-results-1"},
          {"experiment", cfg.experiment},
          {"amos_version", versionString()},
          {"git_commit", gitCommit()},
          {"config", config},
          {"config_hash", hash},
          {"physics", physicsJson(cfg, description_path)},
          {"data", {{"description", {{"path", amos::recordedDataPath(description_path)}, {"fnv1a", records::fileHash(description_path)}}},
                    {"electrical", {{"path", amos::recordedDataPath(electrical_path)}, {"fnv1a", records::fileHash(electrical_path)}}},
                    {"weights", cfg.weights_file.empty()
                                    ? json(nullptr)
                                    : json{{"path", weightsPath}, {"fnv1a", cfg.weights_fingerprint}}}}},
          {"seeds", {{"experiment", cfg.seed},
                     {"rule", "run seed = splitmix64(FNV-1a(\"SEED/EXPERIMENT/KEY\")) mod (2^31 - 1) + 1"},
                     {"runs", seeds}}},
          {"runs_total", runs_total},
          {"shard", shard.empty() ? json(nullptr) : json(shard)},
          {"shard_runs", slice.size()},
          {"started", started},
          {"finished", nullptr},
          {"complete", false},
          {"machine", machineInfo()},
          {"command", command},
          {"sessions", json::array()}};
}

void checkResumable(const json& manifest, const ExperimentConfig& cfg, const std::string& hash, const std::string& shard,
                    const std::string& dir) {
  if (manifest.value("experiment", "") != cfg.experiment)
    throw UsageError("run: " + dir + " holds results of experiment '" + manifest.value("experiment", "") +
                     "'; use another --out");
  // The stored config must be the one of its hash before the hash stands for it (a config
  // edited under its old hash would resume as one configuration and be recorded as another);
  // this configuration, when it has that hash, names the fields edited.
  const json hashed = {{"config", cfg.toJson()}};
  storedConfig(manifest, dir + "/manifest.json", manifest.value("config_hash", "") == hash ? &hashed : nullptr);
  if (manifest.value("config_hash", "") != hash) {
    std::string diff = manifest.contains("config") && manifest["config"].is_object()
                           ? configDifferences(manifest["config"], cfg.toJson())
                           : "";
    if (diff.empty()) diff = "the robot or electrical data files changed";
    throw UsageError("run: " + dir + " was made with a different configuration (" + diff +
                     "); resume with the same options, or use another --out");
  }
  const std::string was = manifest.contains("shard") && manifest["shard"].is_string() ? manifest["shard"].get<std::string>() : "";
  if (was != shard)
    throw UsageError("run: " + dir + " holds " + (was.empty() ? "the whole experiment" : "shard " + was) + ", not " +
                     (shard.empty() ? "the whole experiment" : "shard " + shard) + "; use another --out");
}

std::optional<json> checkResultsManifest(const std::string& dir, const ExperimentConfig& cfg, const std::string& hash,
                                         const std::string& shard) {
  const std::string manifestPath = dir + "/manifest.json", recordsPath = dir + "/records.jsonl";
  std::optional<json> manifest;
  if (fileExists(manifestPath)) {
    manifest = readManifest(manifestPath);
    checkResumable(*manifest, cfg, hash, shard, dir);
    return manifest;
  }
  // Records without a manifest: nothing says which configuration made them, and a new
  // manifest would claim this one for them.
  struct stat st {};
  if (::stat(recordsPath.c_str(), &st) == 0 && (!S_ISREG(st.st_mode) || st.st_size > 0))
    throw UsageError("run: " + dir + " has records.jsonl but no manifest.json: cannot tell which configuration "
                     "made those records; restore the manifest, move records.jsonl away, or use another --out");
  // No manifest: a new directory, or one a run began (its lock, an empty records.jsonl, a
  // manifest's temporary). Anything else is not amos's: a run would write records, a manifest
  // and tables/ among the files there (a tables/heatmap.csv of the user's was overwritten).
  std::vector<std::string> foreign;
  for (const std::string& e : records::directoryEntries(dir))
    if (e != ".lock" && e != "records.jsonl" && e.rfind("manifest.json.tmp", 0) != 0) foreign.push_back(e);
  if (!foreign.empty()) {
    std::string names;
    for (size_t i = 0; i < foreign.size() && i < 3; ++i) names += (i ? ", " : "") + foreign[i];
    if (foreign.size() > 3) names += " and " + std::to_string(foreign.size() - 3) + " more";
    throw UsageError("run: --out " + dir + " is not empty and not an amos results directory (it holds " + names +
                     " but no manifest.json); amos run writes its records, manifest and tables/ into --out: give a "
                     "new or empty directory");
  }
  return manifest;
}

std::optional<json> checkResultsDir(const std::string& dir, const ExperimentConfig& cfg, const std::string& hash,
                                    const std::string& shard, const std::vector<RunSpec>& slice) {
  const std::string recordsPath = dir + "/records.jsonl";
  std::optional<json> manifest = checkResultsManifest(dir, cfg, hash, shard);
  if (!manifest) return manifest;
  std::set<std::string> keys;
  for (const RunSpec& r : slice) keys.insert(r.key);
  forEachRecord(recordsPath, false, [&](json&& r) {
    const std::string k = r["key"].get<std::string>();
    if (!keys.count(k))
      throw std::runtime_error(recordsPath + ": has a record for '" + k + "', which is not a run of this configuration");
  });
  return manifest;
}

}  // namespace amos::app
