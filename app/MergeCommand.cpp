// amos merge OUT SHARD_DIR... (or SHARD_DIR... --out OUT): joins the results directories of
// the shards of one experiment (`amos run --shard K/N`), or sub-grids of it (`--heights`,
// `--gaits`, fewer `--trials`: a column run first), into one, refusing directories made with
// different configurations and runs recorded twice; recomputes the tables (and the weights
// table) from the joined records.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "records/AtomicFile.h"
#include "app/Cli.h"
#include "experiments/OwnerLock.h"
#include "experiments/Experiment.h"
#include "experiments/ExperimentTables.h"
#include "records/FileSystem.h"
#include "experiments/ResultsStore.h"
#include "app/RunSupport.h"
#include "common/Plural.h"

namespace amos::app {

using nlohmann::json;

namespace {

// The fields that choose which cells and repetitions of a grid are run; a directory that
// differs only in these holds some of the grid's runs (same keys, same seeds).
json withoutGridSelection(json config) {
  for (const char* k : {"heights_m", "gaits", "configs", "obstacles", "trials", "omegas"}) config.erase(k);
  return config;
}

bool sameDataFiles(const json& a, const json& b) {
  for (const char* k : {"description", "electrical"}) {
    const json none;
    const json& x = a.contains("data") && a["data"].contains(k) ? a["data"][k] : none;
    const json& y = b.contains("data") && b["data"].contains(k) ? b["data"][k] : none;
    if (!x.is_object() || !y.is_object() || x.value("fnv1a", "") != y.value("fnv1a", "")) return false;
  }
  return true;
}

}  // namespace

int mergeCommand(const std::vector<std::string>& args);
const CommandRegistration kMergeRegistration{"merge", "join the shard results of one experiment into one directory",
                                             mergeCommand};

int mergeCommand(const std::vector<std::string>& argsIn) {
  // Directories are positional; parseOptions takes none, so split them off first.
  std::vector<std::string> positional, args;
  for (size_t i = 0; i < argsIn.size(); ++i) {
    const std::string& a = argsIn[i];
    if (a == "--out" && i + 1 < argsIn.size()) {
      args.push_back(a), args.push_back(argsIn[++i]);
    } else if (!a.empty() && a[0] == '-') {
      args.push_back(a);
    } else {
      positional.push_back(a);
    }
  }
  po::options_description o("merge options");
  o.add_options()
      ("out", po::value<std::string>(), "merged results directory (else the first directory given)")
      ("allow-incomplete", "write the merge even if runs of the experiment are missing (manifest complete: false)");
  po::variables_map vm;
  if (!parseOptions("merge", "OUT SHARD_DIR... | SHARD_DIR... --out OUT", o, args, vm,
                    "\nEvery SHARD_DIR must hold a manifest.json and records.jsonl of the same experiment and\n"
                    "configuration (config_hash), or of a sub-grid of the largest one: the same configuration\n"
                    "but fewer heights, gaits, configs, obstacles, omegas or trials (amos run --heights 0.11\n"
                    "--gaits wave, or --trials 5 of a 20-trial grid), whose runs have the grid's keys and seeds.\n"
                    "A run key found twice, a missing run (unless --allow-incomplete) or an OUT that\n"
                    "already has results is refused (exit 2).\n"))
    return 0;
  std::string out;
  if (vm.count("out")) out = vm["out"].as<std::string>();
  else if (!positional.empty()) out = positional.front(), positional.erase(positional.begin());
  if (out.empty() || positional.empty()) throw UsageError("merge: give OUT and at least one SHARD_DIR");
  if (fileExists(out + "/manifest.json") || fileExists(out + "/records.jsonl"))
    throw UsageError("merge: " + out + " already holds results; merge into a new directory");

  struct Shard {
    std::string dir;
    json manifest;
    std::vector<json> records;
  };
  std::vector<Shard> shards;
  std::map<std::string, std::string> canonical;  // a directory given twice is read once
  namespace fs = std::filesystem;
  for (const std::string& d : positional) {
    if (!fileExists(d + "/manifest.json")) throw UsageError("merge: " + d + " has no manifest.json (not a results directory)");
    std::error_code ec;
    const std::string c = fs::weakly_canonical(d, ec).string();
    if (!ec && canonical.count(c)) {
      std::cerr << "amos merge: note: " << d << " is the same directory as " << canonical[c] << "; read once\n";
      continue;
    }
    canonical[c] = d;
    Shard s{d, readManifest(d + "/manifest.json"), {}};
    const RecordsFile rf = readRecords(d + "/records.jsonl", false);
    if (rf.had_partial_line)
      std::cerr << "amos merge: " << d << "/records.jsonl ends in a partial line (a run in flight when it stopped); skipped\n";
    if (!rf.duplicates.empty()) throw UsageError("merge: " + d + " records '" + rf.duplicates.front() + "' twice");
    s.records = rf.records;
    shards.push_back(std::move(s));
  }
  // The grid is the largest directory's; the others are its shards or sub-grids of it.
  size_t gi = 0;
  for (size_t i = 1; i < shards.size(); ++i)
    if (shards[i].manifest.value("runs_total", 0L) > shards[gi].manifest.value("runs_total", 0L)) gi = i;
  const Shard& grid = shards[gi];
  const json& first = grid.manifest;
  std::map<std::string, std::string> subgrids;  // dir -> how its grid differs; its records are checked below
  for (const Shard& s : shards) {
    if (s.manifest.value("experiment", "") != first.value("experiment", ""))
      throw UsageError("merge: " + s.dir + " is experiment '" + s.manifest.value("experiment", "") + "', " +
                       grid.dir + " is '" + first.value("experiment", "") + "'");
    if (s.manifest.value("config_hash", "") != first.value("config_hash", "")) {
      const json a = withoutGridSelection(first.value("config", json::object()));
      const json b = withoutGridSelection(s.manifest.value("config", json::object()));
      std::string diff = configDifferences(a, b);
      if (diff.empty() && !sameDataFiles(first, s.manifest)) diff = "the robot or electrical data files differ";
      if (!diff.empty())
        throw UsageError("merge: " + s.dir + " was made with a different configuration than " + grid.dir + " (" +
                         diff + ")");
      subgrids[s.dir] = configDifferences(first.value("config", json::object()), s.manifest.value("config", json::object()));
    }
    if (s.manifest.value("git_commit", "") != first.value("git_commit", ""))
      std::cerr << "amos merge: warning: " << s.dir << " was made by commit " << s.manifest.value("git_commit", "")
                << ", " << grid.dir << " by " << first.value("git_commit", "") << "\n";
  }
  // Each run once (docs/results.md): a record found again, identical, in another directory
  // (a merged directory and one of its shards) counts once; a different record of the same
  // run is a conflict.
  std::map<std::string, std::string> owner;  // key -> dir
  std::map<std::string, const json*> byKey;
  std::map<std::pair<std::string, std::string>, long> again;  // (dir, first dir) -> identical records
  std::vector<const json*> all;
  for (const Shard& s : shards)
    for (const json& r : s.records) {
      const std::string k = r["key"].get<std::string>();
      if (owner.count(k)) {
        if (owner[k] == s.dir) continue;  // within one file the first record of a run counts, as in amos run
        if (*byKey[k] != r)
          throw UsageError("merge: run '" + k + "' is recorded differently in " + owner[k] + "/records.jsonl and " +
                           s.dir + "/records.jsonl (overlapping runs of two sessions?); remove one");
        ++again[{s.dir, owner[k]}];
        continue;
      }
      owner[k] = s.dir;
      byKey[k] = &r;
      all.push_back(&r);
    }
  for (const auto& [dirs, n] : again)
    std::cerr << "amos merge: note: " << amos::plural(n, "record") << " of " << dirs.first << (n == 1 ? " is" : " are") << " also in " << dirs.second
              << " (identical); each counted once\n";
  const std::string firstManifest = grid.dir + "/manifest.json";
  ExperimentConfig cfg = ExperimentConfig::fromJson(first["config"], firstManifest + ": config");
  try {
    validate(cfg);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(firstManifest + ": config: " + e.what());
  }
  const std::vector<RunSpec> runs = makeRuns(cfg, 0);
  std::map<std::string, size_t> order;
  for (size_t i = 0; i < runs.size(); ++i) order[runs[i].key] = i;
  for (const auto& [k, d] : owner) {
    if (!order.count(k))
      throw UsageError("merge: " + d + " records '" + k + "', which is not a run of " +
                       (subgrids.count(d) ? "the grid of " + grid.dir + ": " + d +
                                                " was made with a different configuration (" + subgrids[d] +
                                                "), not a sub-grid of it"
                                          : std::string("its configuration")));
    if (subgrids.count(d)) {  // the grid's parameters of the run (seed, c, h...), whatever the run added
      const json p = byKey[k]->value("params", json::object());
      const json want = runs[order[k]].params.toJson();
      for (const auto& [name, v] : want.items())
        // The obstacle spec's {d} depends on the robot's trunk, which merge does not load (makeRuns
        // with offset 0); the same configuration and description file give the same spec.
        if (name != "obstacle" && (!p.is_object() || !p.contains(name) || p[name] != v))
          throw UsageError("merge: " + d + " records '" + k + "' with other parameters than that run of the grid of " +
                           grid.dir + " (" + name + ": " + v.dump() + " vs " +
                           (p.is_object() && p.contains(name) ? p[name].dump() : "absent") +
                           ")");
    }
  }
  std::vector<std::string> missing;
  for (const RunSpec& r : runs)
    if (!owner.count(r.key)) missing.push_back(r.key);
  if (!missing.empty() && !vm.count("allow-incomplete"))
    throw UsageError("merge: " + std::to_string(missing.size()) + " of " + amos::plural(runs.size(), "run") +
                     (missing.size() == 1 ? " is" : " are") + " missing (first: " + missing.front() +
                     "); run the missing shards (or resume them), or pass --allow-incomplete");

  std::sort(all.begin(), all.end(), [&](const json* a, const json* b) {
    return order[(*a)["key"].get<std::string>()] < order[(*b)["key"].get<std::string>()];
  });
  records::makeDirectories(out);
  // One merge per output: a second one into the same directory is refused while this runs.
  const OwnerLock lock(out + "/.lock", "merged results directory " + out);
  if (fileExists(out + "/manifest.json") || fileExists(out + "/records.jsonl"))
    throw UsageError("merge: " + out + " already holds results; merge into a new directory");
  {
    std::string text;
    for (const json* r : all) text += r->dump() + "\n";
    records::writeFileAtomic(out + "/records.jsonl", text);
  }
  // Kept time series: copied.
  for (const Shard& s : shards)
    if (fs::exists(s.dir + "/series"))
      fs::copy(s.dir + "/series", out + "/series", fs::copy_options::recursive | fs::copy_options::skip_existing);
  std::vector<json> recs;
  for (const json* r : all) recs.push_back(*r);
  writeTables(out, cfg, recs);

  json m = first;
  std::string started = first.value("started", ""), finished;
  json from = json::array();
  json seeds = json::object();
  for (const Shard& s : shards) {
    started = std::min(started, s.manifest.value("started", started));
    auto field = [&](const char* k) { return s.manifest.contains(k) ? s.manifest[k] : json(nullptr); };
    if (field("finished").is_string()) finished = std::max(finished, field("finished").get<std::string>());
    from.push_back({{"dir", s.dir}, {"shard", field("shard")}, {"records", s.records.size()},
                    {"started", field("started")}, {"finished", field("finished")},
                    {"complete", s.manifest.value("complete", false)}, {"config_hash", field("config_hash")},
                    {"subgrid", subgrids.count(s.dir) > 0}, {"machine", field("machine")},
                    {"amos_version", field("amos_version")}, {"git_commit", field("git_commit")},
                    {"sessions", s.manifest.value("sessions", json::array())}});
    if (s.manifest.contains("seeds") && s.manifest["seeds"].contains("runs"))
      for (const auto& [k, v] : s.manifest["seeds"]["runs"].items()) seeds[k] = v;
  }
  m["shard"] = nullptr;
  m["shard_runs"] = runs.size();
  m["seeds"]["runs"] = seeds;
  m["started"] = started;
  m["finished"] = finished.empty() ? json(nullptr) : json(finished);
  m["merged"] = utcNow();
  m["merged_by"] = {{"amos_version", versionString()}, {"machine", machineInfo()}};
  m["merged_from"] = from;
  m["records"] = all.size();
  m["complete"] = missing.empty();
  m["missing"] = missing.size();
  m.erase("sessions");
  records::writeFileAtomic(out + "/manifest.json", m.dump(2) + "\n");
  std::cout << "merged " << all.size() << " of " << amos::plural(runs.size(), "run") << " of " << cfg.experiment << " from "
            << amos::plural(shards.size(), "directory", "directories") << " into " << out << (missing.empty() ? "" : " (incomplete)") << "\n";
  return 0;
}

}  // namespace amos::app
