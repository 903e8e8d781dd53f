#include "experiments/ExperimentRuns.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstring>
#include <fstream>
#include <mutex>
#include <new>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "common/ParseJson.h"
#include "common/ReadFile.h"
#include "records/RelativePaths.h"
#include "records/AtomicFile.h"
#include "experiments/EnergyRuns.h"
#include "records/FileSystem.h"
#include "records/NoFollow.h"
#include "sim/Learning.h"
#include "sim/TrialJudge.h"
#include "experiments/TrunkTravel.h"
#include "records/LearnRecord.h"
#include "records/TrialRecord.h"

extern char** environ;

namespace amos::app {

using sim::LearnResult;
using sim::LearnSpec;
using sim::energyResolutionFromName;
using sim::runLearning;
namespace {

using nlohmann::json;

// CPU time of the calling thread (std::clock() would count every worker).
double threadCpu() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string seriesDir(const RunSpec& run) { return "series/" + run.key; }

// A summary's energy figure: NaN (written as null) when absent or not a number.
double figureOf(const json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

// A kept series' summary.json, its paths relative to its own directory (as amos trial
// --out's): render and the report's climbing section resolve them from there.
void writeSeriesSummary(const RunContext& ctx, const std::string& rel, json summary) {
  const std::string dir = ctx.out_dir + "/" + rel;
  records::relativizePaths(summary, dir);
  records::writeFileAtomic(dir + "/summary.json", summary.dump(2) + "\n");
}

json learnRecord(const RunContext& ctx, const RunSpec& run, json rec) {
  const ExperimentConfig& c = ctx.cfg;
  LearnSpec ls;
  ls.cfg.c = run.params.c;
  ls.cfg.control_period_s = 1.0 / c.control_rate_hz;
  ls.cfg.ico.mu = c.mu;
  ls.cfg.ico.learning = true;
  ls.cfg.convergence_time_s = c.convergence_time_s;
  ls.cfg.harness = control::harnessByName(c.harness);
  ls.sim.obstacle = run.params.obstacle;
  ls.sim.seed = run.seed;
  ls.sim.noise = c.noise;
  ls.sim.control_period_s = ls.cfg.control_period_s;
  ls.sim.max_step_s = ctx.max_step_s;
  ls.max_time_s = c.time_limit_s;
  ls.episode_limit_s = c.episode_limit_s;
  ls.success_distance_m = c.distance_m;
  ls.autonomous = c.autonomous;
  if (run.keep_series) {
    const std::string rel = seriesDir(run);
    records::makeDirectoriesInside(ctx.out_dir, rel);
    ls.curve_path = ctx.out_dir + "/" + rel + "/learning.csv";
    rec["series"] = rel;
  }
  const LearnResult r = runLearning(ctx.desc, ls);
  const bool diverged = r.reason.rfind("simulation diverged", 0) == 0;
  records::LearnRecord l;  // the learning record's fields (records/LearnRecord.h)
  l.outcome = diverged ? "diverged" : r.converged ? "converged" : "not-converged";
  l.reason = r.reason;
  l.rho1 = r.rho1;
  l.rho1_right = r.rho1_right;
  l.rho1_left = r.rho1_left;
  l.converged = r.converged;
  l.convergence_time_s = r.converged ? r.convergence_time_s : std::nan("");
  l.rho1_last_change_s = r.converged ? r.rho1_last_change_s : std::nan("");
  l.time_s = r.time_s;
  l.trials = r.trials;
  l.reflexes = r.reflexes;
  l.successes = r.successes;
  l.climbs = r.climbs;
  l.turns = r.turns;
  l.falls = r.falls;
  l.lane_exits = r.lane_exits;
  l.timeouts = r.timeouts;
  l.writeTo(rec);
  if (run.keep_series) {
    json s = rec;
    s.erase("wall_s");
    writeSeriesSummary(ctx, rec["series"].get<std::string>(), std::move(s));
  }
  return rec;
}

json trialRecord(const RunContext& ctx, const RunSpec& run, json rec) {
  const ExperimentConfig& c = ctx.cfg;
  EnergyRunSetup su;
  su.description_path = ctx.description_path;
  su.sim.obstacle = run.params.obstacle;
  su.sim.seed = run.seed;
  su.sim.noise = c.noise;
  su.sim.max_step_s = ctx.max_step_s;
  su.controller.c = run.params.c;
  su.controller.control_period_s = 1.0 / c.control_rate_hz;
  su.controller.ico.learning = false;
  const std::string config = run.params.config.value_or("learned");
  su.controller.bjc_enabled = config != "off";
  su.controller.rho1_initial = su.controller.bjc_enabled ? rec["params"]["rho1"].get<double>() : 0.0;
  su.controller.ico.omega = run.params.omega.value_or(1.0);
  su.controller.harness = control::harnessByName(c.harness);
  su.distance_m = c.distance_m;
  su.time_limit_s = c.time_limit_s;
  su.electrical = ctx.electrical;
  su.reflex_ends_trial = c.reflex_ends_trial;
  su.resolution = energyResolutionFromName(c.energy_resolution);
  std::string rel;
  if (run.keep_series) {
    rel = seriesDir(run);
    records::makeDirectoriesInside(ctx.out_dir, rel);
    su.timeseries_path = ctx.out_dir + "/" + rel + "/timeseries.csv";
    rec["series"] = rel;
  }
  const EnergyRunResult r = runEnergyTrial(su);
  const json& s = r.summary;
  records::TrialRecord t;  // the trial record's fields (records/TrialRecord.h), from the trial's summary
  t.outcome = s["outcome"].get<std::string>();
  t.reason = s["reason"].get<std::string>();
  t.time_s = s["time_s"].get<double>();
  t.distance_m = s["distance_m"].get<double>();
  t.lateral_m = s["lateral_m"].get<double>();
  t.speed_m_s = s["speed_m_s"].get<double>();
  t.max_pitch_deg = s["max_pitch_deg"].get<double>();
  t.max_roll_deg = s["max_roll_deg"].get<double>();
  t.control_steps = s["control_steps"].get<long>();
  t.reflex_periods = s["reflex_periods"].get<long>();
  t.max_bj_deg = s["max_bj_deg"].get<double>();
  t.energy_ws = figureOf(s, "energy_ws");
  t.mean_current_a = figureOf(s, "mean_current_a");
  t.mean_power_w = figureOf(s, "mean_power_w");
  t.specific_resistance = figureOf(s, "specific_resistance");
  if (s.contains("energetics")) {
    const json& e = s["energetics"];
    if (e.contains("energy_by_group_ws")) t.energy_by_group_ws = records::breakdownFromJson(e["energy_by_group_ws"]);
    if (e.contains("energy_by_leg_ws")) t.energy_by_leg_ws = records::breakdownFromJson(e["energy_by_leg_ws"]);
  }
  if (s.contains("phases")) t.phases = records::phasesFromJson(s["phases"]);
  t.writeTo(rec);
  if (run.keep_series) writeSeriesSummary(ctx, rel, s);
  return rec;
}

// ---- transfer: amos emulate + amos robot as child processes ----

struct Child {
  pid_t pid = -1;
  int out = -1;  // read end of its stdout
};

// The children alive now (all workers'), so that a stopped run does not leave them behind.
std::mutex& childrenMutex() {
  static std::mutex m;
  return m;
}
std::set<pid_t>& liveChildren() {
  static std::set<pid_t> s;
  return s;
}
bool& childrenStopped() {  // set by stopRunChildren: no new child after it
  static bool stopped = false;
  return stopped;
}

Child spawn(const std::string& exe, const std::vector<std::string>& args, const std::string& stderr_path) {
  int p[2];
  if (::pipe2(p, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, p[1], 1);
  posix_spawn_file_actions_addopen(&fa, 2, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW, 0644);
  std::vector<std::string> all = {exe};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  Child c;
  const int rc = posix_spawn(&c.pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(p[1]);
  if (rc != 0) {
    ::close(p[0]);
    throw std::runtime_error("cannot start " + exe + ": " + std::strerror(rc));
  }
  c.out = p[0];
  std::lock_guard<std::mutex> lock(childrenMutex());
  liveChildren().insert(c.pid);
  if (childrenStopped()) ::kill(c.pid, SIGKILL);  // started as the run was being stopped
  return c;
}

// Reads until EOF, or until a newline when first_line, or the deadline.
std::string readOut(int fd, double deadline, bool first_line) {
  std::string s;
  char buf[4096];
  while (true) {
    const double left = deadline - wallNow();
    if (left <= 0) break;
    pollfd pf{fd, POLLIN, 0};
    const int pr = ::poll(&pf, 1, static_cast<int>(std::min(left, 1.0) * 1000) + 1);
    if (pr < 0 && errno == EINTR) continue;
    if (pr <= 0) continue;
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    s.append(buf, static_cast<size_t>(n));
    if (first_line && s.find('\n') != std::string::npos) break;
  }
  return s;
}

int reapNow(pid_t pid, double timeout_s) {
  const double deadline = wallNow() + timeout_s;
  int status = 0;
  while (true) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return status;
    if (r < 0) return -1;
    if (wallNow() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      return status;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

int reap(pid_t pid, double timeout_s) {
  const int status = reapNow(pid, timeout_s);
  std::lock_guard<std::mutex> lock(childrenMutex());
  liveChildren().erase(pid);
  return status;
}

std::string lastLine(const std::string& s) {
  size_t end = s.find_last_not_of("\n");
  if (end == std::string::npos) return "";
  const size_t start = s.rfind('\n', end);
  return s.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1) + 1);
}

json transferRecord(const RunContext& ctx, const RunSpec& run, json rec) {
  const ExperimentConfig& c = ctx.cfg;
  const std::string rel = seriesDir(run);
  const std::string dir = ctx.out_dir + "/" + rel;
  records::makeDirectoriesInside(ctx.out_dir, rel);
  // The children write these; a link among them is refused here, before they start.
  for (const char* f : {"emulator.csv", "current.csv", "current.csv.summary.json", "emulate.stderr", "robot.stderr"})
    records::refuseLink(dir + "/" + f);
  rec["series"] = rel;
  const std::string rate = formatNumber(c.control_rate_hz);
  Child emu = spawn(ctx.amos_exe,
                    {"emulate", "--pacing", "lockstep", "--control-rate", rate, "--obstacle",
                     run.params.obstacle, "--seed", std::to_string(run.seed), "--noise",
                     formatNumber(c.noise), "--log", dir + "/emulator.csv", "--description", ctx.description_path,
                     "--electrical", ctx.electrical_path.empty() ? energetics::defaultParameterFile() : ctx.electrical_path},
                    dir + "/emulate.stderr");
  std::string port = readOut(emu.out, wallNow() + 60, true);
  port = port.substr(0, port.find('\n'));
  if (port.empty()) {
    ::kill(emu.pid, SIGKILL);
    reap(emu.pid, 5);
    ::close(emu.out);
    throw std::runtime_error("amos emulate did not print its pty (see " + dir + "/emulate.stderr)");
  }
  const double rho1 = rec["params"]["rho1"].get<double>();
  Child bot = spawn(ctx.amos_exe,
                    {"robot", "--port", port, "--c", formatNumber(run.params.c), "--rho1",
                     formatNumber(rho1), "--omega", formatNumber(run.params.omega.value_or(1.0)), "--control-rate", rate,
                     "--duration", formatNumber(c.duration_s), "--log", dir + "/current.csv", "--json"},
                    dir + "/robot.stderr");
  const std::string botOut = readOut(bot.out, wallNow() + c.duration_s * 2 + 60, false);
  const int botStatus = reap(bot.pid, 10);
  ::close(bot.out);
  ::kill(emu.pid, SIGTERM);
  reap(emu.pid, 10);
  ::close(emu.out);
  json bj;
  try {
    bj = parseJson(lastLine(botOut), "the --json output of amos robot");
  } catch (const json::exception&) {
    throw std::runtime_error("amos robot gave no JSON summary (exit status " + std::to_string(botStatus) + ", see " +
                             dir + "/robot.stderr)");
  }
  {  // the kept files name no directory of this machine (the children wrote absolute paths)
    json kept = bj;
    records::relativizePaths(kept, ctx.out_dir);
    records::writeFileAtomic(dir + "/robot.json", kept.dump(2) + "\n");
    const std::string logSummary = dir + "/current.csv.summary.json";
    try {
      json ls = parseJson(amos::readFileLimited(logSummary, amos::kJsonFileLimit), logSummary);
      records::relativizePaths(ls, ctx.out_dir);
      records::writeFileAtomic(logSummary, ls.dump(2) + "\n");
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception&) {
      // absent or unreadable: amos robot's failure is reported below from its own output
    }
  }
  const TrunkTravel path = trunkTravel(dir + "/emulator.csv", c.distance_m);
  const double lane = sim::TrialRules{}.lane_half_width_m;  // the heatmap's lane
  const std::string stop = bj.value("stop", "");
  const bool linkOk = stop == "duration";
  records::TrialRecord t;  // the trial record's fields (records/TrialRecord.h)
  std::ostringstream strayed;
  strayed << "the trunk left the lane sideways (" << path.max_lateral_m << " m > " << lane << " m) "
          << (path.reached ? "before the goal distance" : "and did not reach the goal distance");
  t.outcome = !linkOk ? "link-failed" : path.max_lateral_m > lane ? "left-lane" : path.reached ? "success" : "timeout";
  t.reason = !linkOk ? "amos robot stopped by " + stop + ": " + bj.value("message", "")
             : path.max_lateral_m > lane ? strayed.str()
             : path.reached              ? "the trunk advanced the goal distance on the emulated robot, within the lane"
                                         : "duration over before the goal distance";
  t.time_s = c.duration_s;
  t.distance_m = path.distance_m;
  t.lateral_m = path.lateral_m;
  t.link = bj.value("link", json::object());
  if (bj.contains("log_summary")) {
    const json& ls = bj["log_summary"];
    t.energy_ws = figureOf(ls, "energy_ws");
    t.mean_current_a = figureOf(ls, "mean_current_a");
    t.mean_power_w = figureOf(ls, "mean_power_w");
  }
  t.writeTo(rec);
  return rec;
}

}  // namespace

double learnedRho1(const RunContext& ctx, const RunSpec& run) {
  if (ctx.cfg.rho1 >= 0) return ctx.cfg.rho1;
  if (!ctx.weights) throw std::runtime_error("no weights table and no fixed rho1");
  return ctx.weights->lookup(run.params.h_m, run.params.c);
}

json executeRun(const RunContext& ctx, const RunSpec& run) {
  const double t0 = wallNow(), c0 = threadCpu();
  json rec = {{"key", run.key}, {"experiment", ctx.cfg.experiment}, {"kind", run.kind == "transfer" ? "trial" : run.kind},
              {"params", run.params.toJson()}};
  if (run.kind != "learn") {
    const bool off = run.params.config.value_or("") == "off";
    rec["params"]["rho1"] = off ? json(nullptr) : json(learnedRho1(ctx, run));
  }
  if (run.kind == "learn") rec = learnRecord(ctx, run, rec);
  else if (run.kind == "trial") rec = trialRecord(ctx, run, rec);
  else rec = transferRecord(ctx, run, rec);
  rec["wall_s"] = wallNow() - t0;
  rec["cpu_s"] = threadCpu() - c0;  // of this worker thread (transfer: without its child processes)
  return rec;
}

void stopRunChildren() {
  std::lock_guard<std::mutex> lock(childrenMutex());
  for (pid_t pid : liveChildren()) ::kill(pid, SIGTERM);  // the emulator removes its link
  for (pid_t pid : liveChildren()) reapNow(pid, 2.0);     // SIGKILL after 2 s
  liveChildren().clear();
  childrenStopped() = true;
}

}  // namespace amos::app
