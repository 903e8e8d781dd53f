#include "experiments/ManifestConfig.h"

#include "records/Hash.h"
#include "records/JsonFields.h"

#include <stdexcept>

namespace amos::app {

using nlohmann::json;

std::string configHashOf(const ExperimentConfig& cfg, const std::string& description_fnv1a,
                         const std::string& electrical_fnv1a) {
  return records::fnv1aHex(cfg.hash() + ":" + description_fnv1a + ":" + electrical_fnv1a);
}

std::string configDifferences(const json& a, const json& b) {
  std::string d;
  for (const auto& [k, v] : a.items()) {
    if (k == "weights_file") continue;
    if (!b.contains(k) || b[k] != v)
      d += (d.empty() ? "" : "; ") + k + ": " + v.dump() + " vs " + (b.contains(k) ? b[k].dump() : "absent");
  }
  for (const auto& [k, v] : b.items())
    if (!a.contains(k)) d += (d.empty() ? "" : "; ") + k + ": absent vs " + v.dump();
  return d;
}

namespace {

std::string fingerprint(const json& manifest, const char* file) {
  return records::textOr(records::objectOrEmpty(records::objectOrEmpty(manifest, "data"), file), "fnv1a");
}

// "FIELD is HERE here but THERE in the configuration of the hash; ..." against a manifest
// of the same hash, or "".
std::string differencesFrom(const json& manifest, const json& hashed) {
  std::string d;
  auto add = [&](const std::string& field, const std::string& here, const std::string& there) {
    d += (d.empty() ? "" : "; ") + field + " is " + here + " here but " + there + " in the configuration of the hash";
  };
  const json& a = records::objectOrEmpty(manifest, "config");
  const json& b = records::objectOrEmpty(hashed, "config");
  for (const auto& [k, v] : a.items())
    if (k != "weights_file" && (!b.contains(k) || b[k] != v)) add(k, v.dump(), b.contains(k) ? b[k].dump() : "absent");
  for (const auto& [k, v] : b.items())
    if (!a.contains(k)) add(k, "absent", v.dump());
  if (hashed.contains("data"))
    for (const char* file : {"description", "electrical"})
      if (fingerprint(manifest, file) != fingerprint(hashed, file))
        add(std::string("data.") + file + ".fnv1a", "\"" + fingerprint(manifest, file) + "\"",
            "\"" + fingerprint(hashed, file) + "\"");
  return d;
}

}  // namespace

ExperimentConfig storedConfig(const json& manifest, const std::string& path, const json* hashed) {
  const ExperimentConfig cfg = ExperimentConfig::fromJson(records::objectOrEmpty(manifest, "config"), path + ": config");
  try {
    validate(cfg);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": config: " + e.what());
  }
  const std::string hash = records::textOr(manifest, "config_hash");
  if (configHashOf(cfg, fingerprint(manifest, "description"), fingerprint(manifest, "electrical")) == hash) return cfg;
  const std::string diff = hashed ? differencesFrom(manifest, *hashed) : "";
  throw std::runtime_error(path + ": config: not the configuration its config_hash was made from (" +
                           (diff.empty() ? "the manifest was edited, or written by another version of amos"
                                         : diff + ": was the manifest edited?") +
                           "); restore the manifest: its records were made with the configuration of the hash");
}

}  // namespace amos::app
