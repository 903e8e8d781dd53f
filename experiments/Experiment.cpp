#include "experiments/Experiment.h"
#include "model/Bounds.h"
#include "common/ParseJson.h"
#include "common/WholeNumber.h"
#include "common/ReadFile.h"

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "experiments/Weights.h"
#include "control/Cpg.h"
#include "model/Description.h"
#include "world/Gaits.h"
#include "common/SplitMix.h"
#include "control/Controller.h"
#include "records/Hash.h"

namespace amos::app {
namespace {

using nlohmann::json;

const std::set<std::string> kKeys = {
    "experiment", "seed", "heights_m", "gaits", "configs", "obstacles", "omegas", "trials", "mu",
    "time_limit_s", "episode_limit_s", "convergence_time_s", "distance_m", "obstacle", "obstacle_face_m",
    "autonomous", "noise", "control_rate_hz", "rho1", "reflex_ends_trial", "series", "duration_s",
    "weights_file", "weights_fingerprint", "energy_resolution", "harness"};

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

// Whole numbers of a JSON file, checked before converting (a double beyond the target type,
// or a negative number for an unsigned one, must not reach the conversion); 20.0 is 20
// (common/WholeNumber.h).
std::uint64_t wholeUnsigned(const json& v) {
  if (v.is_number() && v.get<double>() < 0) throw std::runtime_error("must be >= 0");
  const auto u = wholeUnsignedNumber(v);
  if (!u) throw std::runtime_error("must be a whole number");
  return *u;
}
int wholeInt(const json& v) {
  const auto w = wholeNumber(v);
  if (!w || *w < -2147483647ll || *w > 2147483647ll)
    throw std::runtime_error("must be a whole number in [-2147483647, 2147483647], got " + v.dump());
  return static_cast<int>(*w);
}

// The quick block is read at the top level only (a "quick" inside it is an unknown field).
void readFields(const json& j, ExperimentConfig& c, const std::string& where, bool top = true) {
  if (!j.is_object()) throw std::runtime_error(where + ": expected a JSON object");
  for (const auto& [k, v] : j.items()) {
    if ((top && k == "quick") || k == "_note" || k.rfind("_", 0) == 0) continue;
    if (!kKeys.count(k)) throw std::runtime_error(where + ": unknown field '" + k + "'");
    const std::string f = where + "." + k;
    try {
      if (k == "experiment") c.experiment = v.get<std::string>();
      else if (k == "seed") c.seed = wholeUnsigned(v);
      else if (k == "heights_m") c.heights_m = v.get<std::vector<double>>();
      else if (k == "gaits") {
        c.gaits.clear();
        for (const json& g : v) c.gaits.push_back(g.is_number() ? formatNumber(g.get<double>()) : g.get<std::string>());
      } else if (k == "configs") c.configs = v.get<std::vector<std::string>>();
      else if (k == "omegas") c.omegas = v.get<std::vector<double>>();
      else if (k == "obstacles") {
        c.obstacles.clear();
        for (const json& o : v) {
          NamedObstacle n;
          if (!o.is_object() || !o.contains("name") || !o.contains("spec"))
            throw std::runtime_error("each obstacle needs \"name\" and \"spec\"");
          for (const auto& [ok, ov] : o.items())
            if (ok != "name" && ok != "spec" && ok != "omegas") throw std::runtime_error("unknown obstacle field '" + ok + "'");
          n.name = o["name"].get<std::string>();
          n.spec = o["spec"].get<std::string>();
          if (o.contains("omegas")) n.omegas = o["omegas"].get<std::vector<double>>();
          c.obstacles.push_back(n);
        }
      } else if (k == "trials") c.trials = wholeInt(v);
      else if (k == "mu") c.mu = v.get<double>();
      else if (k == "time_limit_s") c.time_limit_s = v.get<double>();
      else if (k == "episode_limit_s") c.episode_limit_s = v.get<double>();
      else if (k == "convergence_time_s") c.convergence_time_s = v.get<double>();
      else if (k == "distance_m") c.distance_m = v.get<double>();
      else if (k == "obstacle") c.obstacle = v.get<std::string>();
      else if (k == "obstacle_face_m") c.obstacle_face_m = v.get<double>();
      else if (k == "autonomous") c.autonomous = v.get<bool>();
      else if (k == "noise") c.noise = v.get<double>();
      else if (k == "control_rate_hz") c.control_rate_hz = v.get<double>();
      else if (k == "rho1") c.rho1 = v.is_null() ? -1 : v.get<double>();
      else if (k == "reflex_ends_trial") c.reflex_ends_trial = v.get<bool>();
      else if (k == "series") c.series = v.get<std::string>();
      else if (k == "duration_s") c.duration_s = v.get<double>();
      else if (k == "weights_file") c.weights_file = v.get<std::string>();
      else if (k == "energy_resolution") c.energy_resolution = v.get<std::string>();
      else if (k == "harness") c.harness = v.get<std::string>();
      else if (k == "weights_fingerprint") c.weights_fingerprint = v.get<std::string>();
    } catch (const json::exception& e) {
      throw std::runtime_error(f + ": wrong type (" + std::string(e.what()) + ")");
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(f + ": " + e.what());
    }
  }
}

}  // namespace

const std::vector<std::string>& experimentNames() {
  static const std::vector<std::string> n = {"convergence", "weights", "complex", "heatmap", "transfer", "energy"};
  return n;
}

std::string experimentFilePath(const std::string& name) { return model::dataDir() + "/experiments/" + name + ".json"; }

json ExperimentConfig::toJsonBefore29() const {
  json obs = json::array();
  for (const NamedObstacle& o : obstacles) {
    json e = {{"name", o.name}, {"spec", o.spec}};
    if (!o.omegas.empty()) e["omegas"] = o.omegas;
    obs.push_back(e);
  }
  return {{"experiment", experiment},
          {"seed", seed},
          {"heights_m", heights_m},
          {"gaits", gaits},
          {"configs", configs},
          {"obstacles", obs},
          {"omegas", omegas},
          {"trials", trials},
          {"mu", mu},
          {"time_limit_s", time_limit_s},
          {"episode_limit_s", episode_limit_s},
          {"convergence_time_s", convergence_time_s},
          {"distance_m", distance_m},
          {"obstacle", obstacle},
          {"obstacle_face_m", obstacle_face_m},
          {"autonomous", autonomous},
          {"noise", noise},
          {"control_rate_hz", control_rate_hz},
          {"rho1", rho1 >= 0 ? json(rho1) : json(nullptr)},
          {"reflex_ends_trial", reflex_ends_trial},
          {"series", series},
          {"duration_s", duration_s},
          {"energy_resolution", energy_resolution},
          {"weights_file", weights_file},
          {"weights_fingerprint", weights_fingerprint}};
}

json ExperimentConfig::toJson() const {
  json j = toJsonBefore29();
  // Written only when not "fresh", the semantics of every manifest before it had the field:
  // their config and hash stay as they were.
  if (harness != "fresh") j["harness"] = harness;
  return j;
}

ExperimentConfig ExperimentConfig::fromJson(const json& j, const std::string& where) {
  ExperimentConfig c;
  readFields(j, c, where);
  return c;
}

std::string ExperimentConfig::hash() const {
  json j = toJson();
  j.erase("weights_file");
  return records::fnv1aHex(j.dump());
}

std::string experimentKind(const std::string& experiment) {
  if (experiment == "heatmap" || experiment == "energy") return "trial";
  if (experiment == "transfer") return "transfer";
  return "learn";
}

bool ExperimentConfig::needsWeights() const {
  if (rho1 >= 0) return false;
  if (experiment == "energy" || experiment == "transfer") return true;
  if (experiment == "heatmap")
    return std::any_of(configs.begin(), configs.end(), [](const std::string& s) { return s != "off"; });
  return false;
}

ExperimentConfig loadExperiment(const std::string& path, bool quick) {
  const std::string text = readFileLimited(path, kJsonFileLimit);
  json j;
  try {
    j = parseJson(text, path);
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
  ExperimentConfig c;
  readFields(j, c, path);
  // The quick block is read with or without --quick, so that an unknown key or a wrong type in
  // it is found when the file is written, not when --quick is first given (issue 33, class 14).
  if (j.contains("quick")) {
    ExperimentConfig q = c;
    readFields(j["quick"], q, path + ".quick", false);
    if (quick) c = std::move(q);
  } else if (quick) {
    throw std::runtime_error(path + ": has no \"quick\" block for --quick");
  }
  // A relative table path names a file beside the experiment file (as data/experiments/
  // energy.json names ../learned_weights_11cm_wave.json), so it holds from any working
  // directory and in an installed share/amos as in the source tree.
  if (!c.weights_file.empty() && c.weights_file[0] != '/') {
    const auto slash = path.find_last_of('/');
    if (slash != std::string::npos)
      c.weights_file = std::filesystem::path(path.substr(0, slash + 1) + c.weights_file).lexically_normal().string();
  }
  return c;
}

void validate(const ExperimentConfig& c) {
  auto fail = [](const std::string& field, const std::string& why) { throw std::invalid_argument(field + ": " + why); };
  const auto& names = experimentNames();
  if (std::find(names.begin(), names.end(), c.experiment) == names.end())
    fail("experiment", "'" + c.experiment + "' is not one of convergence, weights, complex, heatmap, transfer, energy");
  const bool grid = c.experiment != "complex" && c.experiment != "energy";
  if (grid) {
    if (c.heights_m.empty()) fail("heights", "needs at least one height");
    for (double h : c.heights_m)
      if (!(h >= 0 && h <= 0.4)) fail("heights", "heights are in metres and must be in [0, 0.4], got " + formatNumber(h));
    if (c.obstacle.empty()) fail("obstacle", "needs an obstacle spec template (with {h})");
    // Without {h} every cell would climb the same obstacle while the tables label it with
    // the swept height.
    if (c.obstacle.find("{h}") == std::string::npos)
      fail("obstacle", "'" + c.obstacle + "' has no {h}: the heights would not reach the obstacle");
  } else {
    if (c.obstacles.empty()) fail("obstacles", "needs at least one obstacle");
    std::set<std::string> seen;
    for (const NamedObstacle& o : c.obstacles) {
      if (o.name.empty() || o.name.find_first_of("/= ") != std::string::npos)
        fail("obstacles", "name '" + o.name + "' must be non-empty without '/', '=' or spaces");
      if (!seen.insert(o.name).second) fail("obstacles", "name '" + o.name + "' appears twice");
      for (double w : o.omegas)
        if (!(w >= 0 && w <= 1000)) fail("obstacles", "omega must be in [0, 1000]");
    }
  }
  if (c.gaits.empty()) fail("gaits", "needs at least one gait");
  {
    std::set<double> seen;
    for (const std::string& g : c.gaits) {
      double v = 0;
      try {
        v = gaitC(g);
      } catch (const std::invalid_argument& e) {
        fail("gaits", e.what());
      }
      if (!seen.insert(v).second) fail("gaits", "c = " + formatNumber(v) + " appears twice");
    }
  }
  {
    std::set<double> seen;
    for (double h : c.heights_m)
      if (!seen.insert(std::round(h * 1000)).second) fail("heights", formatH(h) + " appears twice");
  }
  if (c.experiment == "heatmap") {
    if (c.configs.empty()) fail("configs", "needs at least one of learned, learned-x5, off");
    std::set<std::string> seen;
    for (const std::string& s : c.configs) {
      if (s != "learned" && s != "learned-x5" && s != "off") fail("configs", "'" + s + "' is not learned, learned-x5 or off");
      if (!seen.insert(s).second) fail("configs", "'" + s + "' appears twice");
    }
  }
  if (c.experiment == "energy") {
    if (c.omegas.empty()) fail("omegas", "needs at least one omega");
    for (double w : c.omegas)
      if (!(w >= 0 && w <= 1000)) fail("omegas", "omega must be in [0, 1000], got " + formatNumber(w));
  }
  if (!(c.trials >= 1 && c.trials <= 100000)) fail("trials", "must be in [1, 100000]");
  if (!(c.mu >= 0 && c.mu <= 10)) fail("mu", "must be in [0, 10]");
  if (!(c.time_limit_s > 0 && c.time_limit_s <= 1e6)) fail("time-limit", "must be in (0, 1e6] s");
  if (!(c.episode_limit_s > 0 && c.episode_limit_s <= 1e6)) fail("episode-limit", "must be in (0, 1e6] s");
  if (!(c.convergence_time_s > 0 && c.convergence_time_s <= 1e5)) fail("convergence-time", "must be in (0, 1e5] s");
  if (!(c.distance_m > 0 && c.distance_m <= 100)) fail("distance", "must be in (0, 100] m");
  if (!(c.obstacle_face_m >= 0 && c.obstacle_face_m <= 10)) fail("obstacle_face_m", "must be in [0, 10] m");
  if (c.autonomous && c.experiment != "convergence" && c.experiment != "weights")
    fail("autonomous", "learning without resets (--autonomous) is for convergence and weights, in the arena "
                       "(complex's obstacles are single: nothing is left to meet after a turn)");
  if (!model::kSensorNoise.contains(c.noise)) fail("noise", std::string("must be in ") + model::kSensorNoise.text);
  if (!model::kControlRateHz.contains(c.control_rate_hz)) fail("control-rate", std::string("must be in ") + model::kControlRateHz.text);
  if (!(c.rho1 == -1 || (c.rho1 >= 0 && c.rho1 <= 100))) fail("rho1", "must be in [0, 100]");
  if (c.series != "none" && c.series != "first" && c.series != "all") fail("series", "must be none, first or all");
  if (c.energy_resolution != "step" && c.energy_resolution != "period")
    fail("energy-resolution", "must be step or period");
  try {
    control::harnessByName(c.harness);
  } catch (const std::invalid_argument&) {
    fail("harness", "must be fresh or original, got \"" + c.harness + "\"");
  }
  if (c.harness == "original" && c.experiment == "transfer")
    fail("harness", "transfer runs amos robot, which starts a new controller as the real robot does: it is fresh only");
  if (c.harness == "original" && !c.reflex_ends_trial)
    fail("harness", "original ends a trial at the reflex (both sides latched): it needs reflex_ends_trial true");
  if (!(c.duration_s > 0 && c.duration_s <= 1e5)) fail("duration", "must be in (0, 1e5] s");
  // The grid's size before makeRuns builds it (each run is a few hundred bytes of JSON).
  std::vector<std::pair<std::string, double>> dims;
  if (grid) {
    dims = {{"heights", double(c.heights_m.size())}, {"gaits", double(c.gaits.size())}};
    if (c.experiment == "heatmap") dims.push_back({"configs", double(c.configs.size())});
  } else {
    dims = {{"obstacles", double(c.obstacles.size())}, {"gaits", double(c.gaits.size())}};
    if (c.experiment == "energy") {
      double omegas = 0;  // per obstacle: its own omegas or the experiment's
      for (const NamedObstacle& o : c.obstacles) omegas += double(o.omegas.empty() ? c.omegas.size() : o.omegas.size());
      dims = {{"obstacle omegas", omegas}, {"gaits", double(c.gaits.size())}};
    }
  }
  dims.push_back({"trials", double(c.trials)});
  double runs = 1;
  std::string product;
  for (const auto& [name, n] : dims) {
    runs *= n;
    product += (product.empty() ? "" : " x ") + formatNumber(n) + " " + name;
  }
  if (runs > kMaxRuns)
    fail("trials", "the grid would have " + product + " = " + formatNumber(runs) + " runs, more than the limit of " +
                       formatNumber(kMaxRuns));
}

double gaitC(const std::string& g) {
  try {
    return control::gaitByName(g);
  } catch (const std::invalid_argument&) {
  }
  char* end = nullptr;
  const double v = std::strtod(g.c_str(), &end);
  if (g.empty() || end != g.c_str() + g.size())
    throw std::invalid_argument("'" + g + "' is neither a gait (" + world::gaitNames(", ") + ") nor a number c");
  return control::validateC(v);
}

std::string formatH(double h) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", h);
  return b;
}

std::string formatNumber(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::uint64_t runSeed(std::uint64_t experimentSeed, const std::string& experiment, const std::string& key) {
  const std::string s = std::to_string(experimentSeed) + "/" + experiment + "/" + key;
  return splitmix64(records::fnv1a64(s)) % 2147483647ull + 1;
}

json RunParams::toJson() const {
  json j = {{"h_m", h_m}, {"c", c}, {"obstacle", obstacle}, {"seed", seed}, {"rep", rep}};
  j["gait"] = gait ? json(*gait) : json(nullptr);
  if (obstacle_name) j["obstacle_name"] = *obstacle_name;
  if (config) j["config"] = *config;
  if (omega) j["omega"] = *omega;
  if (mu) j["mu"] = *mu;
  return j;
}

RunParams RunParams::fromJson(const json& j) {
  RunParams p;
  p.h_m = j.at("h_m").get<double>();
  p.c = j.at("c").get<double>();
  if (j.contains("gait") && !j["gait"].is_null()) p.gait = j["gait"].get<std::string>();
  p.obstacle = j.at("obstacle").get<std::string>();
  if (j.contains("obstacle_name")) p.obstacle_name = j["obstacle_name"].get<std::string>();
  if (j.contains("config")) p.config = j["config"].get<std::string>();
  if (j.contains("omega")) p.omega = j["omega"].get<double>();
  if (j.contains("mu")) p.mu = j["mu"].get<double>();
  p.seed = j.at("seed").get<std::uint64_t>();
  p.rep = j.at("rep").get<int>();
  return p;
}

std::vector<RunSpec> makeRuns(const ExperimentConfig& c, double front_offset_m) {
  std::vector<RunSpec> runs;
  const std::string kind = c.kind();
  const std::string d = formatNumber(std::max(0.0, c.obstacle_face_m - front_offset_m));
  auto add = [&](const std::string& key, RunParams params, int rep) {
    RunSpec r;
    r.key = key;
    r.kind = kind;
    r.seed = runSeed(c.seed, c.experiment, key);
    params.seed = r.seed;
    params.rep = rep;
    if (kind == "learn") params.mu = c.mu;
    r.params = std::move(params);
    r.keep_series = c.series == "all" || (c.series == "first" && rep == 0);
    runs.push_back(std::move(r));
  };
  auto gaitParams = [&](const std::string& g) {
    RunParams p;
    p.c = gaitC(g);
    try {
      control::gaitByName(g);
      p.gait = g;
    } catch (const std::invalid_argument&) {
    }
    return p;
  };
  const bool grid = c.experiment != "complex" && c.experiment != "energy";
  if (grid) {
    for (double h : c.heights_m) {
      const std::string spec = replaceAll(replaceAll(c.obstacle, "{h}", formatNumber(h)), "{d}", d);
      for (const std::string& g : c.gaits) {
        const RunParams gp = gaitParams(g);
        const std::string cell = "h=" + formatH(h) + "/c=" + formatNumber(gp.c);
        const std::vector<std::string> configs = c.experiment == "heatmap" ? c.configs : std::vector<std::string>{""};
        for (const std::string& conf : configs)
          for (int rep = 0; rep < c.trials; ++rep) {
            RunParams p = gp;
            p.h_m = h;
            p.obstacle = spec;
            std::string key = cell;
            if (!conf.empty()) {
              p.config = conf;
              p.omega = conf == "learned-x5" ? 5.0 : 1.0;
              key += "/config=" + conf;
            }
            add(key + "/rep=" + std::to_string(rep), p, rep);
          }
      }
    }
  } else {
    for (const NamedObstacle& o : c.obstacles) {
      const std::string spec = replaceAll(o.spec, "{d}", d);
      for (const std::string& g : c.gaits) {
        const RunParams gp = gaitParams(g);
        const std::string cell = "obstacle=" + o.name + "/c=" + formatNumber(gp.c);
        std::vector<double> omegas = {1.0};
        if (c.experiment == "energy") omegas = o.omegas.empty() ? c.omegas : o.omegas;
        for (double w : omegas)
          for (int rep = 0; rep < c.trials; ++rep) {
            RunParams p = gp;
            p.obstacle = spec;
            p.obstacle_name = o.name;
            double h = 0;
            try {
              h = obstacleHeight(spec);
            } catch (const std::invalid_argument&) {
            }
            p.h_m = h;
            std::string key = cell;
            if (c.experiment == "energy") {
              p.config = "omega";
              p.omega = w;
              key += "/omega=" + formatNumber(w);
            }
            add(key + "/rep=" + std::to_string(rep), p, rep);
          }
      }
    }
  }
  return runs;
}

std::vector<RunSpec> shardOf(const std::vector<RunSpec>& runs, int k, int n) {
  std::vector<RunSpec> out;
  for (size_t i = 0; i < runs.size(); ++i)
    if (static_cast<int>(i % static_cast<size_t>(n)) == k) out.push_back(runs[i]);
  return out;
}

std::pair<int, int> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  auto bad = [&]() {
    return std::invalid_argument("--shard must be K/N with 0 <= K < N <= 100000 (K counts from 0, as Slurm's "
                                 "SLURM_ARRAY_TASK_ID), got '" + text + "'");
  };
  if (slash == std::string::npos) throw bad();
  try {
    size_t p1 = 0, p2 = 0;
    const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
    const int k = std::stoi(a, &p1), n = std::stoi(b, &p2);
    if (p1 != a.size() || p2 != b.size() || a.empty() || b.empty() || a[0] == '-' || b[0] == '-') throw bad();
    if (!(n >= 1 && n <= 100000 && k >= 0 && k < n)) throw bad();
    return {k, n};
  } catch (const std::logic_error&) {
    throw bad();
  }
}

}  // namespace amos::app
