// amos merge OUT SHARD_DIR... (or SHARD_DIR... --out OUT): joins the results directories of
// the shards of one experiment (`amos run --shard K/N`), or sub-grids of it (`--heights`,
// `--gaits`, fewer `--trials`: a column run first), into one, refusing directories made with
// different configurations and runs recorded twice; recomputes the tables (and the weights
// table) from the joined records. A learning experiment's directory run with a smaller
// budget (time_limit_s) joins too, less its runs that used that budget up (--time-limit).
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "records/AtomicFile.h"
#include "records/RelativePaths.h"
#include "records/SameRun.h"
#include "app/Cli.h"
#include "experiments/Experiment.h"
#include "experiments/ExperimentTables.h"
#include "records/FileSystem.h"
#include "records/JsonFields.h"
#include "records/LearnRecord.h"
#include "records/StagedDir.h"
#include "experiments/ResultsStore.h"
#include "app/RunSupport.h"
#include "common/Plural.h"
#include "common/Provenance.h"

namespace amos::app {

using nlohmann::json;

namespace {

// The fields that choose which cells and repetitions of a grid are run; a directory that
// differs only in these holds some of the grid's runs (same keys, same seeds).
json withoutGridSelection(json config) {
  for (const char* k : {"heights_m", "gaits", "configs", "obstacles", "trials", "omegas"}) config.erase(k);
  return config;
}

// A learning run's simulated-time budget (config.time_limit_s); 0 if absent.
double budgetOf(const json& manifest) {
  return records::numberOr(records::objectOrEmpty(manifest, "config"), "time_limit_s", 0);
}

// The manifest's fingerprint of a data file (data.FILE.fnv1a); "" if absent.
std::string dataFingerprint(const json& manifest, const char* file) {
  return records::textOr(records::objectOrEmpty(records::objectOrEmpty(manifest, "data"), file), "fnv1a");
}

// Both manifests give the robot and electrical files the same fingerprints.
bool sameDataFiles(const json& a, const json& b) {
  for (const char* k : {"description", "electrical"})
    if (dataFingerprint(a, k) != dataFingerprint(b, k)) return false;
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
    if ((a == "--out" || a == "--time-limit") && i + 1 < argsIn.size()) {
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
      ("allow-incomplete", "write the merge even if runs of the experiment are missing (manifest complete: false)")
      ("time-limit", po::value<double>(), "learning experiments: the merged directory's simulated-time budget [s] "
                                          "(default: the grid's); inputs run with a smaller one lose their runs "
                                          "that used it up, to run again on resume");
  po::variables_map vm;
  if (!parseOptions("merge", "OUT SHARD_DIR... | SHARD_DIR... --out OUT", o, args, vm,
                    "\nEvery SHARD_DIR must hold a manifest.json and records.jsonl of the same experiment and\n"
                    "configuration (config_hash), or of a sub-grid of the largest one: the same configuration\n"
                    "but fewer heights, gaits, configs, obstacles, omegas or trials (amos run --heights 0.11\n"
                    "--gaits wave, or --trials 5 of a 20-trial grid), whose runs have the grid's keys and seeds.\n"
                    "A learning experiment's directory (weights, complex, convergence) run with a smaller\n"
                    "budget (time_limit_s) than the merge's (--time-limit S, else the grid's) joins too: its\n"
                    "records that ended before the budget (converged, diverged) are taken, those that used it\n"
                    "up (not-converged) left out, to run again when OUT resumes as the grid at S. A budget is\n"
                    "never reduced: an input with a larger one than the merge's is refused.\n"
                    "A run key found twice, a missing run (unless --allow-incomplete) or an OUT that\n"
                    "already has results or any other file is refused (exit 2). OUT is complete or absent: the\n"
                    "merge is written beside it (OUT.tmp-XXXXXX) and renamed onto it at the end.\n"))
    return 0;
  std::string out;
  if (vm.count("out")) out = vm["out"].as<std::string>();
  else if (!positional.empty()) out = positional.front(), positional.erase(positional.begin());
  if (out.empty() || positional.empty()) throw UsageError("merge: give OUT and at least one SHARD_DIR");
  if (fileExists(out + "/manifest.json") || fileExists(out + "/records.jsonl"))
    throw UsageError("merge: " + out + " already holds results; merge into a new directory");
  // The merge is made beside OUT and renamed onto it (records::StagedDir): OUT must be new or
  // an empty directory, never one with files of someone else's that the rename would replace.
  if (const std::vector<std::string> in = records::directoryEntries(out); !in.empty())
    throw UsageError("merge: " + out + " is not empty (it holds " + in.front() +
                     (in.size() > 1 ? " and " + amos::plural(in.size() - 1, "more entry", "more entries") : "") +
                     "); merge into a new or empty directory");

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
  // Every manifest's config must be the one of its hash: the comparisons below trust the
  // hashes, and the merge runs on the grid's config. A manifest of the same hash whose config
  // is intact names the fields edited.
  auto intact = [](const Shard& s) {
    try {
      storedConfig(s.manifest, s.dir + "/manifest.json");
      return true;
    } catch (const std::runtime_error&) {
      return false;
    }
  };
  for (const Shard& s : shards) {
    if (intact(s)) continue;
    const json* hashed = nullptr;
    for (const Shard& o : shards)
      if (&o != &s && o.manifest["config_hash"] == s.manifest["config_hash"] && intact(o)) hashed = &o.manifest;
    storedConfig(s.manifest, s.dir + "/manifest.json", hashed);  // throws, naming the file
  }
  // The grid is the largest directory's (of equal ones, learning: the largest budget's); the
  // others are its shards or sub-grids of it.
  const bool learning = experimentKind(shards.front().manifest.value("experiment", "")) == "learn";
  size_t gi = 0;
  for (size_t i = 1; i < shards.size(); ++i) {
    const long n = shards[i].manifest.value("runs_total", 0L), g = shards[gi].manifest.value("runs_total", 0L);
    if (n > g || (learning && n == g && budgetOf(shards[i].manifest) > budgetOf(shards[gi].manifest))) gi = i;
  }
  const Shard& grid = shards[gi];
  const json& first = grid.manifest;
  // The merge's learning budget: --time-limit raises the grid's, never lowers it.
  const double gridBudget = budgetOf(first);
  double budget = gridBudget;
  if (vm.count("time-limit")) {
    budget = vm["time-limit"].as<double>();
    if (!learning)
      throw UsageError("merge: --time-limit raises the budget of learning runs (weights, complex, convergence); " +
                       grid.dir + " holds " + first.value("experiment", "") + " runs");
    if (!(budget > 0 && budget <= 1e6)) throw UsageError("merge: --time-limit must be in (0, 1e6] s");
    if (budget < gridBudget)
      throw UsageError("merge: --time-limit " + formatNumber(budget) + " is below the budget of " + grid.dir + " (" +
                       formatNumber(gridBudget) + " s): a learning budget is never reduced");
  }
  std::map<std::string, std::string> subgrids;  // dir -> how its grid differs; its records are checked below
  std::set<std::string> selection;              // dirs of fewer cells or trials than the grid
  std::map<std::string, double> smaller;        // dir -> its budget, below the merge's
  for (const Shard& s : shards) {
    if (s.manifest.value("experiment", "") != first.value("experiment", ""))
      throw UsageError("merge: " + s.dir + " is experiment '" + s.manifest.value("experiment", "") + "', " +
                       grid.dir + " is '" + first.value("experiment", "") + "'");
    if (learning && budgetOf(s.manifest) > budget)
      throw UsageError("merge: " + s.dir + " was run with a learning budget of " + formatNumber(budgetOf(s.manifest)) +
                       " s, more than the merge's " + formatNumber(budget) + " s (" +
                       (vm.count("time-limit") ? std::string("--time-limit") : "the budget of the grid, " + grid.dir) +
                       "): a budget is never reduced (its runs that used it up have no record of a smaller one); "
                       "give --time-limit " + formatNumber(budgetOf(s.manifest)) + " to raise the others' to it");
    if (learning && budgetOf(s.manifest) < budget) smaller[s.dir] = budgetOf(s.manifest);
    if (s.manifest.value("config_hash", "") != first.value("config_hash", "")) {
      json a = withoutGridSelection(first.value("config", json::object()));
      json b = withoutGridSelection(s.manifest.value("config", json::object()));
      if (learning) a.erase("time_limit_s"), b.erase("time_limit_s");  // the budgets: above
      std::string diff = configDifferences(a, b);
      if (diff.empty() && !sameDataFiles(first, s.manifest)) diff = "the robot or electrical data files differ";
      if (!diff.empty())
        throw UsageError("merge: " + s.dir + " was made with a different configuration than " + grid.dir + " (" +
                         diff + ")");
      json fa = first.value("config", json::object()), fb = s.manifest.value("config", json::object());
      subgrids[s.dir] = configDifferences(fa, fb);
      if (learning) fa.erase("time_limit_s"), fb.erase("time_limit_s");
      if (!configDifferences(fa, fb).empty()) selection.insert(s.dir);
    }
    if (s.manifest.value("git_commit", "") != first.value("git_commit", ""))
      std::cerr << "amos merge: warning: " << s.dir << " was made by commit " << s.manifest.value("git_commit", "")
                << ", " << grid.dir << " by " << first.value("git_commit", "") << "\n";
  }
  // A smaller budget's input gives the records that ended before it (LearnRecord::endedBeforeBudget):
  // the merge's budget would end those runs in the same way; the others run again on resume.
  std::map<std::string, size_t> leftOut;
  for (Shard& s : shards) {
    if (!smaller.count(s.dir)) continue;
    std::vector<json> taken;
    for (json& r : s.records)
      if (records::LearnRecord::fromJson(r).endedBeforeBudget()) taken.push_back(std::move(r));
    const size_t left = s.records.size() - taken.size();
    s.records = std::move(taken);
    std::cerr << "amos merge: took " << amos::plural(s.records.size(), "record") << " of " << s.dir << ", "
              << (left == 0 ? "none used up its " + formatNumber(smaller[s.dir]) + " s budget\n"
                            : "left out " + std::to_string(left) + " that used up its " + formatNumber(smaller[s.dir]) +
                                  " s budget: " + (left == 1 ? "it runs" : "they run") + " again at " +
                                  formatNumber(budget) + " s when " + out + " resumes\n");
    leftOut[s.dir] = left;
  }
  // Each run once (docs/results.md): a record found again, identical apart from its timings
  // (records/SameRun.h), in another directory (a merged directory and one of its shards, a
  // run computed twice) counts once, the first one kept; a different record of the same run
  // is a conflict.
  std::map<std::string, std::string> owner;  // key -> dir
  std::map<std::string, const json*> byKey;
  std::map<std::pair<std::string, std::string>, long> again;  // (dir, first dir) -> identical records
  std::vector<const json*> all;
  for (const Shard& s : shards)
    for (const json& r : s.records) {
      const std::string k = r["key"].get<std::string>();
      if (owner.count(k)) {
        if (owner[k] == s.dir) continue;  // within one file the first record of a run counts, as in amos run
        if (!records::sameRun(*byKey[k], r))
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
  ExperimentConfig cfg = storedConfig(first, firstManifest);  // checked above
  json m = first;
  // The first shard's data paths are relative to that shard: made absolute here, and
  // relative to OUT below.
  if (m.contains("data") && m["data"].is_object())
    for (auto& [k, v] : m["data"].items())
      if (v.is_object() && v.contains("path") && v["path"].is_string()) {
        const std::string p = v["path"];
        if (!p.empty() && p[0] != '/') v["path"] = std::filesystem::absolute(amos::resolveRecordedPath(p, grid.dir)).string();
      }
  if (budget != gridBudget) {  // the grid's configuration at the merge's budget, and its hash as amos run makes it
    const std::string desc = dataFingerprint(first, "description"), el = dataFingerprint(first, "electrical");
    cfg.time_limit_s = budget;
    m["config"]["time_limit_s"] = budget;
    m["config_hash"] = configHashOf(cfg, desc, el);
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
  // Complete or absent: everything is written into a temporary beside OUT, renamed onto it at
  // the end (a merge killed or out of space midway leaves OUT as it was, and the same merge
  // then runs again). One merge per OUT: a second one is refused while this one runs.
  records::StagedDir stage(out, "the merged results");
  const std::string to = stage.path();
  {
    std::string text;
    for (const json* r : all) text += r->dump() + "\n";
    records::writeFileAtomic(to + "/records.jsonl", text);
  }
  // Kept time series: copied; of a smaller budget's input only those of the records taken.
  const auto copyOptions = fs::copy_options::recursive | fs::copy_options::skip_existing;
  for (const Shard& s : shards) {
    if (!fs::exists(s.dir + "/series")) continue;
    if (!smaller.count(s.dir)) {
      fs::copy(s.dir + "/series", to + "/series", copyOptions);
      continue;
    }
    for (const json& r : s.records) {
      const std::string rel = r.contains("series") && r["series"].is_string() ? r["series"].get<std::string>() : "";
      if (rel.rfind("series/", 0) != 0 || rel.find("..") != std::string::npos || !fs::exists(s.dir + "/" + rel)) continue;
      fs::create_directories(to + "/" + rel);
      fs::copy(s.dir + "/" + rel, to + "/" + rel, copyOptions);
    }
  }
  std::vector<json> recs;
  for (const json* r : all) recs.push_back(*r);
  writeTables(to, cfg, recs);

  std::string started = first.value("started", ""), finished;
  json from = json::array();
  json seeds = json::object();
  for (const Shard& s : shards) {
    started = std::min(started, s.manifest.value("started", started));
    auto field = [&](const char* k) { return s.manifest.contains(k) ? s.manifest[k] : json(nullptr); };
    if (field("finished").is_string()) finished = std::max(finished, field("finished").get<std::string>());
    from.push_back({{"dir", std::filesystem::absolute(s.dir).string()}, {"shard", field("shard")}, {"records", s.records.size()},
                    {"started", field("started")}, {"finished", field("finished")},
                    {"complete", s.manifest.value("complete", false)}, {"config_hash", field("config_hash")},
                    {"subgrid", selection.count(s.dir) > 0}, {"machine", field("machine")},
                    {"amos_version", field("amos_version")}, {"git_commit", field("git_commit")},
                    {"sessions", s.manifest.value("sessions", json::array())}});
    if (smaller.count(s.dir)) from.back()["time_limit_s"] = smaller[s.dir], from.back()["left_out"] = leftOut[s.dir];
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
  records::relativizePaths(m, to);  // the shards' directories, as every manifest: relative (issue #34)
  records::writeFileAtomic(to + "/manifest.json", m.dump(2) + "\n");
  stage.commit();
  std::cout << "merged " << all.size() << " of " << amos::plural(runs.size(), "run") << " of " << cfg.experiment << " from "
            << amos::plural(shards.size(), "directory", "directories") << " into " << out << (missing.empty() ? "" : " (incomplete)") << "\n";
  return 0;
}

}  // namespace amos::app
