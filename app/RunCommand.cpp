// amos run NAME: one of the study's six experiments as a grid of runs, in parallel,
// resumable, optionally one shard of it (docs/experiments.md, docs/results.md).
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <new>
#include <set>
#include <thread>

#include "records/RelativePaths.h"
#include "records/AtomicFile.h"
#include "app/BridgeApp.h"
#include "app/Cli.h"
#include "experiments/Experiment.h"
#include "experiments/ExperimentRuns.h"
#include "experiments/ExperimentTables.h"
#include "records/FileSystem.h"
#include "experiments/OwnerLock.h"
#include "experiments/Progress.h"
#include "app/ResolveWeights.h"
#include "experiments/ResultsStore.h"
#include "app/RunStop.h"
#include "app/RunSupport.h"
#include "model/Obstacles.h"
#include "records/Hash.h"
#include "common/Plural.h"
#include "common/SplitFields.h"
#include "common/StartThreads.h"

namespace amos::app {
namespace {

using nlohmann::json;

// Every entry counts, the last too ("0.02,0.04," has an empty one).
template <class T, class F>
std::vector<T> splitList(const std::string& text, const std::string& opt, F convert) {
  std::vector<T> out;
  if (text.empty()) throw UsageError("run: --" + opt + " needs at least one value");
  for (const std::string& item : splitFields(text)) {
    if (item.empty()) throw UsageError("run: --" + opt + ": empty entry in '" + text + "'");
    try {
      out.push_back(convert(item));
    } catch (const std::exception&) {
      throw UsageError("run: --" + opt + ": '" + item + "' is not valid");
    }
  }
  return out;
}

double toDouble(const std::string& s) {
  size_t p = 0;
  const double v = std::stod(s, &p);
  if (p != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
  return v;
}

std::string selfExe() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) throw std::runtime_error("cannot find the amos executable (/proc/self/exe)");
  return std::string(buf, static_cast<size_t>(n));
}

// The table's lookup falls back to the nearest cells: say how many (h, c) points of the grid
// it does not cover (a table whose grid is still being filled), with the first one's reason.
void warnUncoveredCells(const std::string& experiment, const WeightsTable& t, const std::string& path,
                        const std::vector<RunSpec>& runs) {
  std::vector<std::pair<double, double>> points;
  for (const RunSpec& r : runs) points.push_back({r.params.h_m, r.params.c});
  const WeightsTable::Coverage cov = t.coverage(points);
  if (cov.uncovered == 0) return;
  std::cerr << "amos run " << experiment << ": warning: " << path << " does not cover " << cov.uncovered << " of the "
            << cov.points << " (h, c) points of this grid; they take the nearest cells' values (" << cov.first << ")\n";
}
}  // namespace

int runCommand(const std::vector<std::string>& args);
const CommandRegistration kRunRegistration{"run", "run one of the six experiments: parallel, resumable, sharded",
                                           runCommand};

int runCommand(const std::vector<std::string>& argsIn) {
  std::vector<std::string> args = argsIn;
  std::string name;
  if (!args.empty() && !args[0].empty() && args[0][0] != '-') name = args[0], args.erase(args.begin());

  po::options_description o("run options");
  o.add_options()
      ("out", po::value<std::string>(), "results directory (required); re-running into it resumes")
      ("quick", "the experiment file's small version (minutes)")
      ("experiment-file", po::value<std::string>(), "experiment definition JSON instead of data/experiments/NAME.json")
      ("jobs", po::value<int>(), "parallel runs (default: the cores this process may use)")
      ("shard", po::value<std::string>(), "K/N: run only the K-th (0-based) of N disjoint slices")
      ("list", "print the runs (key and seed) of this slice and exit")
      ("seed", po::value<unsigned long long>(), "experiment seed (run seeds derive from it and the run key)")
      ("trials", po::value<int>(), "repetitions per cell")
      ("heights", po::value<std::string>(), "obstacle heights in metres, e.g. 0.02,0.05")
      ("gaits", po::value<std::string>(), "gaits, e.g. wave,fast-tripod (or c values)")
      ("configs", po::value<std::string>(), "heatmap: learned,learned-x5,off")
      ("obstacles", po::value<std::string>(), "complex/energy: names of the file's obstacles to keep, e.g. step8,stairs")
      ("omegas", po::value<std::string>(), "energy: factors on rho1, e.g. 0.1,1,10")
      ("mu", po::value<double>(), "ICO learning rate of learning runs")
      ("time-limit", po::value<double>(), "trial time limit; for learning runs the simulated time budget [s]")
      ("episode-limit", po::value<double>(), "learning: one approach ends after this long [s]")
      ("convergence-time", po::value<double>(), "learning: rho1 unchanged this long counts as converged [s]")
      ("distance", po::value<double>(), "goal distance of a trial / success distance of an approach [m]")
      ("obstacle", po::value<std::string>(), "obstacle spec template ({h} = height, {d} = distance to the face)")
      ("autonomous", "learning without resets (obstacle default then arena:h={h},d=0.75)")
      ("noise", po::value<double>(), "uniform sensor noise amplitude")
      ("control-rate", po::value<double>(), "control rate [Hz]")
      ("rho1", po::value<double>(), "heatmap/energy/transfer: this fixed rho1 instead of the weights table")
      ("weights", po::value<std::string>(), "learned-weights table (default: data/learned_weights.json)")
      ("series", po::value<std::string>(), "time series to keep: none, first (rep 0 of each cell), all")
      ("duration", po::value<double>(), "transfer: seconds of amos robot per run")
      ("allow-dirty", "write under the repository's results/ from a build with uncommitted changes (the manifest says so)")
      ("harness", po::value<std::string>(), "original or fresh: how trials and learning episodes start (docs/experiments.md)")
      ("energy-resolution", po::value<std::string>(), "trials: step (servo bus at every physics step) or period (control-period means, ~6x cheaper)")
      ("description", po::value<std::string>(), "robot description JSON (default: data/amos2.json); part of the config hash")
      ("electrical", po::value<std::string>(), "servo electrical parameters JSON (default: data/servo_electrical.json); part of the config hash");
  po::variables_map vm;
  if (!parseOptions("run", "NAME [options] --out DIR", o, args, vm,
                    "\nNAME: convergence | weights | complex | heatmap | transfer | energy (docs/experiments.md).\n"
                    "Records go to DIR/records.jsonl one line per finished run; re-running the same command resumes\n"
                    "(finished runs are skipped). Tables are rewritten at the end. Exit 1 if a run failed.\n"))
    return 0;

  // --- configuration: file, quick block, command line
  std::string file;
  if (vm.count("experiment-file")) file = vm["experiment-file"].as<std::string>();
  else if (!name.empty()) {
    const auto& names = experimentNames();
    if (std::find(names.begin(), names.end(), name) == names.end())
      throw UsageError("run: unknown experiment '" + name + "' (convergence, weights, complex, heatmap, transfer, energy)");
    file = experimentFilePath(name);
  } else
    throw UsageError("run: give an experiment NAME (convergence, weights, complex, heatmap, transfer, energy)");
  ExperimentConfig cfg;
  try {
    cfg = loadExperiment(file, vm.count("quick") > 0);
  } catch (const std::runtime_error& e) {
    throw UsageError(std::string("run: ") + e.what());
  }
  if (!name.empty() && cfg.experiment != name)
    throw UsageError("run: " + file + " defines experiment '" + cfg.experiment + "', not '" + name + "'");
  if (vm.count("seed")) cfg.seed = vm["seed"].as<unsigned long long>();
  if (vm.count("trials")) cfg.trials = vm["trials"].as<int>();
  if (vm.count("heights")) cfg.heights_m = splitList<double>(vm["heights"].as<std::string>(), "heights", toDouble);
  if (vm.count("gaits"))
    cfg.gaits = splitList<std::string>(vm["gaits"].as<std::string>(), "gaits", [](const std::string& s) { return s; });
  if (vm.count("configs"))
    cfg.configs = splitList<std::string>(vm["configs"].as<std::string>(), "configs", [](const std::string& s) { return s; });
  if (vm.count("omegas")) cfg.omegas = splitList<double>(vm["omegas"].as<std::string>(), "omegas", toDouble);
  if (vm.count("obstacles")) {
    std::vector<NamedObstacle> keep;
    for (const std::string& n :
         splitList<std::string>(vm["obstacles"].as<std::string>(), "obstacles", [](const std::string& s) { return s; })) {
      auto it = std::find_if(cfg.obstacles.begin(), cfg.obstacles.end(), [&](const NamedObstacle& x) { return x.name == n; });
      if (it == cfg.obstacles.end()) {
        std::string known;
        for (const NamedObstacle& x : cfg.obstacles) known += (known.empty() ? "" : ", ") + x.name;
        throw UsageError("run: --obstacles: '" + n + "' is not an obstacle of " + file + " (" + known + ")");
      }
      keep.push_back(*it);
    }
    cfg.obstacles = keep;
  }
  if (vm.count("mu")) cfg.mu = vm["mu"].as<double>();
  if (vm.count("time-limit")) cfg.time_limit_s = vm["time-limit"].as<double>();
  if (vm.count("episode-limit")) cfg.episode_limit_s = vm["episode-limit"].as<double>();
  if (vm.count("convergence-time")) cfg.convergence_time_s = vm["convergence-time"].as<double>();
  if (vm.count("distance")) cfg.distance_m = vm["distance"].as<double>();
  if (vm.count("autonomous")) {  // which experiments allow it: validate() below
    cfg.autonomous = true;
    if (!vm.count("obstacle") && cfg.obstacle.rfind("step:", 0) == 0) cfg.obstacle = "arena:h={h},d=0.75";
  }
  if (vm.count("obstacle")) cfg.obstacle = vm["obstacle"].as<std::string>();
  if (vm.count("noise")) cfg.noise = vm["noise"].as<double>();
  if (vm.count("control-rate")) cfg.control_rate_hz = vm["control-rate"].as<double>();
  if (vm.count("rho1")) cfg.rho1 = vm["rho1"].as<double>();
  if (vm.count("series")) cfg.series = vm["series"].as<std::string>();
  if (vm.count("duration")) cfg.duration_s = vm["duration"].as<double>();
  if (vm.count("energy-resolution")) cfg.energy_resolution = vm["energy-resolution"].as<std::string>();
  if (vm.count("harness")) cfg.harness = vm["harness"].as<std::string>();
  try {
    validate(cfg);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("run: ") + e.what());
  }

  // --- data: description, electrical parameters, weights table
  RunContext ctx;
  // Absolute, so that the manifest can name them relative to the results directory.
  ctx.description_path = std::filesystem::absolute(
      vm.count("description") ? vm["description"].as<std::string>() : model::defaultDescriptionPath());
  ctx.desc = model::loadDescription(ctx.description_path);
  const std::string elPath = std::filesystem::absolute(
      vm.count("electrical") ? vm["electrical"].as<std::string>() : energetics::defaultParameterFile());
  ctx.electrical = energetics::loadElectricalParams(elPath);
  ctx.electrical_path = elPath;
  if (cfg.needsWeights()) {  // --list too: it checks what a run checks
    ResolvedWeights w = resolveWeights(
        vm.count("weights") ? std::optional<std::string>(vm["weights"].as<std::string>()) : std::nullopt, cfg.weights_file,
        [&](const std::string& wp) {
          return "run: " + cfg.experiment + " needs the learned-weights table, and there is none at " + wp +
                 ": run `amos run weights --out DIR` and pass --weights DIR/weights.json (or copy it to " +
                 defaultWeightsPath() + "), or give a fixed --rho1";
        },
        "run: --weights: ");
    ctx.weights = std::move(w.table);
    cfg.weights_file = w.path;
    cfg.weights_fingerprint = records::fileHash(w.path);
  } else if (vm.count("weights")) {
    throw UsageError("run: --weights is not used by " + cfg.experiment +
                     (cfg.rho1 >= 0 ? " with a fixed --rho1" : std::string()));
  }
  ctx.cfg = cfg;
  ctx.amos_exe = selfExe();

  // --- runs and the slice
  std::vector<RunSpec> all;
  try {
    all = makeRuns(cfg, ctx.desc.trunk.length / 2);
    std::set<std::string> specs;
    for (const RunSpec& r : all) specs.insert(r.params.obstacle);
    for (const std::string& s : specs) model::makeTerrain(s, ctx.desc.trunk.length / 2);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("run: obstacle: ") + e.what());
  }
  if (ctx.weights) warnUncoveredCells(cfg.experiment, *ctx.weights, cfg.weights_file, all);
  if (ctx.weights && ctx.weights->harness != cfg.harness)
    std::cerr << "amos run " << cfg.experiment << ": warning: " << cfg.weights_file << " was learned with the "
              << ctx.weights->harness << " harness, this run is " << cfg.harness
              << " (docs/experiments.md, \"The harness\"): re-learn the table with amos run weights for a like protocol\n";
  std::string shardText;
  std::vector<RunSpec> slice = all;
  if (vm.count("shard")) {
    try {
      const auto [k, n] = parseShard(vm["shard"].as<std::string>());
      slice = shardOf(all, k, n);
      shardText = std::to_string(k) + "/" + std::to_string(n);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("run: ") + e.what());
    }
  }
  int jobs = vm.count("jobs") ? vm["jobs"].as<int>() : usableCores();
  if (!(jobs >= 1 && jobs <= 1024)) throw UsageError("run: --jobs must be in [1, 1024]");
  const std::string hash = configHash(cfg, ctx.description_path, elPath);
  std::optional<json> resumed;
  if (vm.count("out")) resumed = checkResultsDir(vm["out"].as<std::string>(), cfg, hash, shardText, slice);
  if (vm.count("list")) {
    for (const RunSpec& r : slice) std::cout << r.key << " seed=" << r.seed << "\n";
    return 0;
  }
  if (!vm.count("out")) throw UsageError("run: --out DIR is required");
  const std::string out = vm["out"].as<std::string>();
  ctx.out_dir = out;

  // --- the results directory: new, or resumed with the same configuration (checked above,
  // before the lock, so that a refused directory is left untouched); under the lock it is
  // checked again, as another process may have made it meanwhile.
  const std::string started = utcNow();
  json manifest;
  const std::string manifestPath = out + "/manifest.json";
  const bool dirty = dirtyBuildAllowed("run", out, vm.count("allow-dirty") > 0);
  records::makeDirectories(out);
  const OwnerLock lock(out + "/.lock", "results directory " + out);
  StopSignals signals;  // from here a signal ends the run through stopRun
  resumed = checkResultsManifest(out, cfg, hash, shardText);  // records: checked as they are read below
  if (resumed) {
    manifest = *resumed;
  } else {
    manifest = newManifest(cfg, hash, ctx.description_path, elPath, all.size(), slice, shardText, argsIn, started);
  }
  json session = {{"started", started}, {"finished", nullptr}, {"jobs", jobs}, {"machine", machineInfo()},
                  {"amos_version", versionString()}, {"git_commit", gitCommit()}};
  if (dirty) session["dirty_build"] = true, manifest["dirty_build"] = true;
  manifest["sessions"].push_back(session);
  records::relativizePaths(manifest, out);  // this machine's directories stay out (also of older manifests)
  manifest["finished"] = nullptr;
  manifest["complete"] = false;
  records::writeFileAtomic(manifestPath, manifest.dump(2) + "\n");

  const std::string recordsPath = out + "/records.jsonl";
  std::set<std::string> done;
  std::set<std::string> sliceKeys;
  for (const RunSpec& r : slice) sliceKeys.insert(r.key);
  const RecordsFile existing = forEachRecord(recordsPath, true, [&](json&& r) {  // keys only: memory is not the file
    const std::string k = r["key"].get<std::string>();
    if (!sliceKeys.count(k))
      throw std::runtime_error(recordsPath + ": has a record for '" + k + "', which is not a run of this configuration");
    done.insert(k);
  });
  if (existing.had_partial_line)
    std::cerr << "amos run: discarded a partial last line of " << recordsPath << " (" << existing.partial_bytes
              << " bytes: a run that was being written when the last session stopped)\n";
  if (!existing.duplicates.empty())
    std::cerr << "amos run: warning: " << recordsPath << " has " << amos::plural(existing.duplicates.size(), "duplicate key")
              << " (first: " << existing.duplicates.front() << "); the first record of each counts\n";
  std::vector<RunSpec> pending;
  for (const RunSpec& r : slice)
    if (!done.count(r.key)) pending.push_back(r);
  jobs = std::max(1, std::min<int>(jobs, static_cast<int>(std::max<size_t>(pending.size(), 1))));
  std::cerr << "amos run " << cfg.experiment << (vm.count("quick") ? " (quick)" : "") << ": " << amos::plural(slice.size(), "run")
            << (shardText.empty() ? "" : " in shard " + shardText + " of " + std::to_string(all.size())) << ", "
            << done.size() << " already done, " << pending.size() << " to run on " << amos::plural(jobs, "job") << " -> " << out << "\n";

  // --- workers. A signal (SIGINT, SIGTERM, SIGHUP), a failed append or no memory stops the run:
  // no new run starts, the main thread closes the writer (so no record is half written) and
  // exits; runs in flight are dropped, to be run again on resume (runs take minutes, and their
  // results are determined by their keys).
  RecordWriter writer(recordsPath);
  Progress progress(std::cerr, ::isatty(2) == 1, static_cast<long>(slice.size()), static_cast<long>(done.size()));
  std::atomic<size_t> next{0};
  std::atomic<long> errors{0};
  std::atomic<int> running{jobs};
  std::atomic<bool> writeFailed{false};
  constexpr size_t kNone = static_cast<size_t>(-1);
  std::atomic<size_t> outOfMemory{kNone};  // the pending run that met std::bad_alloc
  std::mutex errMutex;
  std::vector<std::string> errorLines;
  std::string writeError;
  auto stopping = [&] { return StopSignals::requested() || writeFailed || outOfMemory != kNone; };
  // Nothing may escape a thread's function (std::terminate): out of memory, in a run or while
  // its end is reported, stops the run like a failed write, since every other run would meet it.
  auto worker = [&]() {
    size_t i = kNone;
    try {
      while (!stopping()) {
        i = next++;
        if (i >= pending.size()) break;
        const RunSpec& run = pending[i];
        try {
          const json rec = executeRun(ctx, run);
          if (!writer.append(rec)) break;
          const std::string outcome = rec.value("outcome", "");
          progress.finished(run.key, outcome, outcome == "diverged", rec.value("wall_s", 0.0));
        } catch (const records::WriteError& e) {
          std::lock_guard<std::mutex> lock(errMutex);
          if (!writeFailed) writeError = e.what();
          writeFailed = true;
        } catch (const std::bad_alloc&) {
          throw;
        } catch (const std::exception& e) {
          ++errors;
          {
            std::lock_guard<std::mutex> lock(errMutex);
            errorLines.push_back(run.key + ": " + e.what());
          }
          progress.finished(run.key, std::string("error: ") + e.what(), true, 0);
        }
      }
    } catch (...) {
      size_t none = kNone;
      outOfMemory.compare_exchange_strong(none, i < pending.size() ? i : pending.size());
    }
    --running;
  };
  // Fewer workers than --jobs when the system refuses a thread (the results do not depend on
  // the jobs); none at all stops the run as a failed write does, resumable.
  StartedThreads threads = startThreads(jobs, worker);
  if (threads.started() < jobs) {
    running -= jobs - threads.started();
    manifest["sessions"].back()["jobs"] = threads.started();
    manifest["sessions"].back()["jobs_requested"] = jobs;
    if (threads.started() > 0)
      std::cerr << "amos run: warning: " << threads.failure() << "; running on " << amos::plural(threads.started(), "job")
                << " instead of " << jobs << " (the results do not depend on the jobs; the limit of processes and threads, "
                << "ulimit -u, or memory is exhausted)\n";
  }
  while (running > 0 && !stopping()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (running > 0 || stopping() || threads.started() == 0) {
    writer.close();
    progress.close();
    StopReport stop;
    stop.signo = StopSignals::requested() ? StopSignals::signal() : 0;
    {
      std::lock_guard<std::mutex> lock(errMutex);
      stop.error = writeError;
      stop.errors = errorLines;
    }
    if (stop.error.empty() && outOfMemory != kNone) {
      const size_t i = outOfMemory;
      stop.error = "out of memory (std::bad_alloc)" + (i < pending.size() ? " in run " + pending[i].key : std::string()) +
                   ": the address-space limit (ulimit -v) or the machine's memory is exhausted";
      stop.cause = "out of memory";
      stop.label = "out of memory";
    } else if (stop.error.empty() && threads.started() == 0) {
      stop.error = threads.failure() + " (no worker could start: the limit of processes and threads, ulimit -u, or memory "
                                       "is exhausted; the records already written are kept)";
      stop.cause = "a worker thread that could not start";
      stop.label = "thread error";
      stop.in_flight = "no run was started";
    }
    stop.recorded = static_cast<long>(done.size()) + writer.appended();
    stop.total = static_cast<long>(slice.size());
    stop.ran = writer.appended();
    stop.failed = errors.load();
    stop.out = out;
    stop.resume = resumeCommand(ctx.amos_exe, argsIn);
    // Runs still in flight are dropped with the process (their threads never append), and
    // so are their child processes (transfer).
    stopRunChildren();
    std::_Exit(stopRun(manifest, manifestPath, stop, std::cerr));
  }
  threads.join();
  progress.close();

  // --- tables and the manifest
  const RecordsFile final = readRecords(recordsPath, false);
  writeTables(out, cfg, final.records);
  std::set<std::string> have;
  for (const json& r : final.records) have.insert(r["key"].get<std::string>());
  const bool complete = have.size() == sliceKeys.size();
  const std::string finished = utcNow();
  manifest["sessions"].back()["finished"] = finished;
  manifest["sessions"].back()["ran"] = static_cast<long>(pending.size()) - errors.load();
  manifest["sessions"].back()["errors"] = errors.load();
  manifest["finished"] = finished;
  manifest["complete"] = complete;
  manifest["records"] = have.size();
  records::writeFileAtomic(manifestPath, manifest.dump(2) + "\n");
  for (const std::string& l : errorLines) std::cerr << "amos run: error: " << l << "\n";
  std::cerr << "amos run " << cfg.experiment << ": " << have.size() << "/" << amos::plural(slice.size(), "run") << " recorded"
            << (errors ? ", " + std::to_string(errors.load()) + " failed (re-run the same command to retry them)" : "")
            << "; tables in " << out << "/tables" << (cfg.experiment == "weights" ? ", weights in " + out + "/weights.json" : "")
            << "\n";
  return errors ? 1 : 0;
}

}  // namespace amos::app
