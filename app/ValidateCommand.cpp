// amos validate: measured current of a robot log (amos robot / CurrentLogger CSV) against the
// model's prediction for the same commands.
//
// Method. The real robot measures no joint angles, so the joint motion comes from the Simbody
// model driven by the logged commands: each record's 19 commands go through the link's own
// encoding (byte quantisation, trim and its clipping, then the trim removed again: exactly what
// amos emulate's servos receive), the model advances one control period (the log's median
// period), and energetics::ServoBus turns the period's servo duty and speed into the bus current;
// its period-end value is what the ZAP 25 samples. If the log has joint angles (q_TR0..q_BJ,
// radians) energetics::replay (commands + angles) is used instead and no model is run.
// Alignment: the answer of cycle k is sampled when the request arrives, before the servos have
// acted on cycle k's command, so it is compared with the prediction after command k-lag
// (--lag, default 1; the lag scan in the results shows which fits best). Only fresh records
// (a valid answer in that cycle) are compared.
// Phases: the legs the controller had in swing during the compared period, from the logged
// commands: a leg swings while its CTr command is above stance + 3/4 (top - stance), with stance
// the command's lower quartile and top its maximum over the log (the controller lifts a leg by
// raising CTr: stance about 0.6, swing 1.0, threshold 0.9). Labels:
// "stance" (no leg in swing), "swing R0", "swing R0+R2+L1", ... (wave gait: one leg at a time).
#include <sys/stat.h>

#include <algorithm>
#include <stdexcept>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "records/AtomicFile.h"
#include "model/Bounds.h"
#include "app/BridgeApp.h"
#include "app/Cli.h"
#include "records/FileSystem.h"
#include "bridge/RobotLog.h"
#include "bridge/Codec.h"
#include "energetics/Replay.h"
#include "energetics/ServoBus.h"
#include "model/Obstacles.h"
#include "model/SimRobot.h"
#include "sim/Limits.h"
#include "sim/Loop.h"

namespace amos::app {

using sim::LoopOptions;
using sim::PeriodLimit;
using sim::TrialController;
using sim::TrialObserver;
using sim::runLoop;
namespace {

using bridge::logPeriod;
using bridge::readRobotLog;
using bridge::RobotLog;

const double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Prediction {
  std::vector<double> current_a, current_mean_a, x_m;
  std::vector<int> adc;
  std::vector<std::string> phase;
  std::string method;
  double distance_m = kNaN;
};

// The commanded swing legs of every record (see the header comment).
std::vector<std::string> commandedPhases(const RobotLog& log, std::array<double, kLegs>* threshold) {
  for (int leg = 0; leg < kLegs; ++leg) {
    std::vector<double> c;
    for (const MotorFrame& m : log.cmd)
      if (!std::isnan(m.cmd[motorIndex(JointKind::CTr, leg)])) c.push_back(m.cmd[motorIndex(JointKind::CTr, leg)]);
    (*threshold)[leg] = kNaN;  // never swings
    if (c.empty()) continue;
    std::sort(c.begin(), c.end());
    const double stance = c[c.size() / 4], top = c.back();  // a leg stands >= 50 % of the time in every gait
    if (top - stance > 0.1) (*threshold)[leg] = stance + 0.75 * (top - stance);
  }
  std::vector<std::string> out;
  for (const MotorFrame& m : log.cmd) {
    std::string s;
    for (int leg = 0; leg < kLegs; ++leg)
      if (m.cmd[motorIndex(JointKind::CTr, leg)] > (*threshold)[leg]) s += (s.empty() ? "" : "+") + std::string(legName(leg));
    out.push_back(s.empty() ? "stance" : "swing " + s);
  }
  return out;
}

// The logged commands, one per period, as the servos received them (quantised, trimmed,
// clipped), back to the joint's command. Reads no sensors.
class LoggedCommands : public TrialController {
 public:
  LoggedCommands(const RobotLog& log, const bridge::Codec& codec) : log_(log), codec_(codec) {}
  MotorFrame step(const SensorFrame&) override {
    // The loop's PeriodLimit is the log's length, so this holds unless the two are rewired.
    if (next_ >= log_.cmd.size()) throw std::logic_error("validate: replay asked for more periods than the log has");
    const MotorFrame& logged = log_.cmd[next_++];
    MotorFrame m;
    for (int i = 0; i < kMotors; ++i) {
      const double servo = codec_.positionCommand(i, codec_.positionByte(i, logged.cmd[i]));
      m.cmd[i] = std::clamp(servo - codec_.config().motors[i].trim, -1.0, 1.0);
    }
    return m;
  }

 private:
  const RobotLog& log_;
  const bridge::Codec& codec_;
  std::size_t next_ = 0;
};

// The bus current of every period (what the ZAP 25 samples) and the trunk's x.
class BusPrediction : public TrialObserver {
 public:
  BusPrediction(const energetics::ElectricalParams& ep, double period, Prediction& p) : bus_(ep), period_(period), p_(p) {}
  void afterPeriod(const RobotIO& robot, const SensorFrame&, const MotorFrame&) override {
    const energetics::StepRecord r = bus_.step(robot.servoSample(), period_);
    p_.current_a.push_back(r.bus_current_end_a);
    p_.current_mean_a.push_back(r.bus_current_a);
    p_.adc.push_back(r.sensor_count);
    p_.x_m.push_back(robot.trunkPose().x);
  }

 private:
  energetics::ServoBus bus_;
  double period_;
  Prediction& p_;
};

Prediction predictWithModel(const RobotLog& log, const bridge::Codec& codec, const model::Description& desc,
                            const std::string& obstacle, double period, const energetics::ElectricalParams& ep) {
  model::SimOptions so;
  so.obstacle = obstacle;
  so.control_period_s = period;
  so.noise = 0;
  model::SimRobot sim(desc, so);
  Prediction p;
  p.method = "simbody";
  BusPrediction bus(ep, period, p);
  LoggedCommands commands(log, codec);
  PeriodLimit records(static_cast<long>(log.cmd.size()));
  LoopOptions lo;
  lo.sense = false;  // the model only replays the commands
  const double x0 = sim.trunkPose().x;
  runLoop(sim, &commands, {&bus}, records, lo);
  p.distance_m = p.x_m.back() - x0;
  return p;
}

Prediction predictWithReplay(const RobotLog& log, const energetics::ElectricalParams& ep, double period) {
  energetics::RecordedTrajectory tr;
  tr.time_s = log.t;
  for (std::size_t k = 0; k < log.t.size(); ++k) {
    energetics::MotorRow c{};
    for (int i = 0; i < kMotors; ++i) c[i] = std::isnan(log.cmd[k].cmd[i]) ? 0.0 : log.cmd[k].cmd[i];
    tr.command.push_back(c);
    tr.joint_rad.push_back(log.q[k]);
  }
  energetics::ReplayOptions ro;
  ro.source = energetics::ReplaySource::CommandPosition;
  ro.last_period_s = period;
  const energetics::ReplayResult rr = energetics::replay(ep, tr, ro);
  Prediction p;
  p.method = "replay (logged commands and joint angles)";
  for (const energetics::StepRecord& r : rr.steps) {
    p.current_a.push_back(r.bus_current_end_a);
    p.current_mean_a.push_back(r.bus_current_a);
    p.adc.push_back(r.sensor_count);
    p.x_m.push_back(kNaN);
  }
  return p;
}

struct Metrics {
  long n = 0;
  double measured_mean_a = kNaN, predicted_mean_a = kNaN, bias_a = kNaN, rmse_a = kNaN, rmse_quantised_a = kNaN,
         correlation = kNaN, energy_measured_ws = 0, energy_predicted_ws = 0, energy_diff_pct = kNaN;
};

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json toJson(const Metrics& m) {
  return {{"n", m.n},
          {"measured_mean_a", num(m.measured_mean_a)},
          {"predicted_mean_a", num(m.predicted_mean_a)},
          {"bias_a", num(m.bias_a)},
          {"rmse_a", num(m.rmse_a)},
          {"rmse_quantised_a", num(m.rmse_quantised_a)},
          {"correlation", num(m.correlation)},
          {"energy_measured_ws", m.energy_measured_ws},
          {"energy_predicted_ws", m.energy_predicted_ws},
          {"energy_diff_pct", num(m.energy_diff_pct)}};
}

struct Pair {
  std::size_t k, j;  // log record, prediction index
};

// meas[k] vs pred[j] over the pairs; dt[k] weights the energies; U the supply voltage.
Metrics metrics(const std::vector<Pair>& pairs, const RobotLog& log, const Prediction& p, const std::vector<double>& dt,
                double U, const bridge::SerialConfig& cfg) {
  Metrics m;
  m.n = static_cast<long>(pairs.size());
  if (pairs.empty()) return m;
  double sm = 0, sp = 0, smm = 0, spp = 0, smp = 0, se = 0, seq = 0;
  for (const Pair& q : pairs) {
    const double a = log.current[q.k], b = p.current_a[q.j], bq = cfg.current.amps(p.adc[q.j]);
    sm += a;
    sp += b;
    smm += a * a;
    spp += b * b;
    smp += a * b;
    se += (b - a) * (b - a);
    seq += (bq - a) * (bq - a);
    m.energy_measured_ws += U * a * dt[q.k];
    m.energy_predicted_ws += U * b * dt[q.k];
  }
  const double n = static_cast<double>(pairs.size());
  m.measured_mean_a = sm / n;
  m.predicted_mean_a = sp / n;
  m.bias_a = m.predicted_mean_a - m.measured_mean_a;
  m.rmse_a = std::sqrt(se / n);
  m.rmse_quantised_a = std::sqrt(seq / n);
  const double vm = smm / n - m.measured_mean_a * m.measured_mean_a;
  const double vp = spp / n - m.predicted_mean_a * m.predicted_mean_a;
  const double cov = smp / n - m.measured_mean_a * m.predicted_mean_a;
  if (vm > 1e-12 && vp > 1e-12) m.correlation = cov / std::sqrt(vm * vp);
  if (m.energy_measured_ws != 0) m.energy_diff_pct = 100.0 * (m.energy_predicted_ws - m.energy_measured_ws) / m.energy_measured_ws;
  return m;
}

std::vector<Pair> pairsFor(const RobotLog& log, int lag) {
  std::vector<Pair> v;
  for (std::size_t k = 0; k < log.t.size(); ++k) {
    const long j = static_cast<long>(k) - lag;
    if (j < 0 || j >= static_cast<long>(log.t.size()) || !log.fresh[k]) continue;
    v.push_back({k, static_cast<std::size_t>(j)});
  }
  return v;
}

}  // namespace

int validateCommand(const std::vector<std::string>& args);
const CommandRegistration kValidateRegistration{"validate", "measured vs predicted current of a robot log",
                                                validateCommand};

int validateCommand(const std::vector<std::string>& args) {
  po::options_description o("validate options");
  o.add_options()
      ("log", po::value<std::string>(), "the robot log (CSV of amos robot); also the first positional argument")
      ("out", po::value<std::string>(), "directory for validation.json and validation.csv")
      ("lag", po::value<int>()->default_value(1), "compare record k with the prediction after command k-LAG (0..10)")
      ("obstacle", po::value<std::string>()->default_value("none"), "the terrain the robot walked on (as amos trial)")
      ("control-rate", po::value<double>(), "model period 1/HZ (default: the log's median period)")
      ("description", po::value<std::string>(), "robot description JSON (default: data/amos2.json)")
      ("electrical", po::value<std::string>(), "servo electrical parameters (default: data/servo_electrical.json)")
      ("json", "print the summary as one JSON document on stdout (the human lines go to stderr)");
  addSerialConfigOption(o);
  std::vector<std::string> a = args;
  if (!a.empty() && a[0].rfind("-", 0) != 0) {  // LOG as the first argument
    a.insert(a.begin(), "--log");
  }
  po::variables_map vm;
  if (!parseOptions("validate", "LOG [options]", o, a, vm,
                    "\nMeasured (fresh records) vs predicted current: RMSE, bias (predicted - measured), correlation,\n"
                    "energy difference in % of the measured, over the log and per phase (the legs the\n"
                    "controller had in swing: CTr command near its top). See docs/bridge.md.\n"))
    return 0;
  if (!vm.count("log")) throw UsageError("validate: missing LOG");
  const int lag = vm["lag"].as<int>();
  if (lag < 0 || lag > 10) throw UsageError("validate: --lag must be in 0..10");
  const std::string obstacle = vm["obstacle"].as<std::string>();
  const std::string descPath = vm.count("description") ? vm["description"].as<std::string>() : model::defaultDescriptionPath();
  const model::Description desc = model::loadDescription(descPath);
  try {
    model::makeTerrain(obstacle, desc.trunk.length / 2);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("validate: --obstacle: ") + e.what());
  }
  if (vm.count("control-rate") && !(vm["control-rate"].as<double>() >= 1 && vm["control-rate"].as<double>() <= 1000))
    throw UsageError("validate: --control-rate must be in " + std::string(model::kControlRateHz.text));
  const std::string elecPath = vm.count("electrical") ? vm["electrical"].as<std::string>() : energetics::defaultParameterFile();
  const energetics::ElectricalParams ep = energetics::loadElectricalParams(elecPath);
  const bridge::SerialConfig cfg = serialConfigFromOptions(vm);
  const bridge::Codec codec(cfg);
  const std::string path = vm["log"].as<std::string>();
  const RobotLog log = readRobotLog(path, cfg);
  if (log.partial_bytes > 0)
    std::cerr << "amos validate: warning: " << path << ": skipped a partial last line (" << log.partial_bytes
              << " bytes without a newline, as a crash while logging leaves it)\n";

  std::vector<double> dt(log.t.size());
  for (std::size_t k = 0; k + 1 < log.t.size(); ++k) dt[k] = log.t[k + 1] - log.t[k];
  const double period = vm.count("control-rate") ? 1.0 / vm["control-rate"].as<double>() : logPeriod(log, path);
  dt.back() = period;
  long irregular = 0;
  for (std::size_t k = 0; k + 1 < dt.size(); ++k) irregular += std::abs(dt[k] - period) > 0.25 * period;

  Prediction p = log.q.empty() ? predictWithModel(log, codec, desc, obstacle, period, ep) : predictWithReplay(log, ep, period);
  std::array<double, kLegs> swingThreshold{};
  p.phase = commandedPhases(log, &swingThreshold);
  const double U = ep.supply_voltage_v;
  const std::vector<Pair> pairs = pairsFor(log, lag);
  const Metrics overall = metrics(pairs, log, p, dt, U, cfg);
  if (overall.n == 0) throw std::runtime_error(path + ": no fresh records to compare");

  std::map<std::string, std::vector<Pair>> byPhase;
  for (const Pair& q : pairs) byPhase[p.phase[q.j]].push_back(q);
  std::vector<std::pair<std::string, Metrics>> phases;
  for (const auto& [name, v] : byPhase) phases.emplace_back(name, metrics(v, log, p, dt, U, cfg));
  std::sort(phases.begin(), phases.end(), [](const auto& x, const auto& y) { return x.second.n > y.second.n; });

  nlohmann::json lagScan = nlohmann::json::array();
  int bestLag = lag;
  double bestRmse = overall.rmse_a;
  for (int L = 0; L <= 3; ++L) {
    const Metrics m = metrics(pairsFor(log, L), log, p, dt, U, cfg);
    lagScan.push_back({{"lag", L}, {"rmse_a", num(m.rmse_a)}, {"correlation", num(m.correlation)}});
    if (m.n > 0 && m.rmse_a < bestRmse) {
      bestRmse = m.rmse_a;
      bestLag = L;
    }
  }
  long fresh = 0;
  for (int f : log.fresh) fresh += f;

  nlohmann::json j = {{"log", path},
                      {"method", p.method},
                      {"records", log.t.size()},
                      {"fresh_records", fresh},
                      {"period_s", period},
                      {"irregular_periods", irregular},
                      {"lag_cycles", lag},
                      {"best_lag_cycles", bestLag},
                      {"lag_scan", lagScan},
                      {"obstacle", obstacle},
                      {"electrical", elecPath},
                      {"description", descPath},
                      {"adc_lsb_a", cfg.current.amps(129) - cfg.current.amps(128)},
                      {"model_distance_m", num(p.distance_m)},
                      {"swing_ctr_threshold", [&] {
                         nlohmann::json t;
                         for (int leg = 0; leg < kLegs; ++leg) t[legName(leg)] = num(swingThreshold[leg]);
                         return t;
                       }()},
                      {"overall", toJson(overall)},
                      {"version", versionString()}};
  nlohmann::json ph = nlohmann::json::array();
  for (const auto& [name, m] : phases) {
    nlohmann::json e = toJson(m);
    e["phase"] = name;
    e["share"] = static_cast<double>(m.n) / static_cast<double>(overall.n);
    ph.push_back(e);
  }
  j["phases"] = ph;

  if (vm.count("out")) {
    const std::string dir = vm["out"].as<std::string>();
    records::makeDirectories(dir);
    std::ostringstream csv;
    csv << "t_s,cycle,fresh,measured_raw,measured_a,predicted_a,predicted_raw,predicted_mean_a,phase,model_x_m\n";
    char buf[256];
    for (std::size_t k = 0; k < log.t.size(); ++k) {
      const long jj = static_cast<long>(k) - lag;
      std::snprintf(buf, sizeof(buf), "%.6f,%lld,%d,%d,%.4f", log.t[k], log.cycle[k], log.fresh[k], log.raw[k], log.current[k]);
      csv << buf;
      if (jj >= 0) {
        std::snprintf(buf, sizeof(buf), ",%.6f,%d,%.6f,%s,%.6f", p.current_a[jj], p.adc[jj], p.current_mean_a[jj],
                      p.phase[jj].c_str(), p.x_m[jj]);
        csv << buf;
      } else {
        csv << ",,,,,";
      }
      csv << "\n";
    }
    records::writeFileAtomic(dir + "/validation.csv", csv.str());
    j["timeseries"] = dir + "/validation.csv";
    records::writeFileAtomic(dir + "/validation.json", j.dump(2) + "\n");
  }

  // Under --json, stdout is the one JSON document and the human lines go to stderr.
  std::ostream& human = vm.count("json") ? std::cerr : std::cout;
  human << std::fixed << std::setprecision(3) << "validate " << path << ": " << overall.n << " fresh records of "
            << log.t.size() << " compared (lag " << lag << ", period " << period * 1000 << " ms, " << p.method << ")\n"
            << "  overall: measured " << overall.measured_mean_a << " A, predicted " << overall.predicted_mean_a
            << " A, bias " << overall.bias_a << " A, RMSE " << overall.rmse_a << " A (vs predicted ADC "
            << overall.rmse_quantised_a << " A), correlation " << overall.correlation << ", energy "
            << overall.energy_measured_ws << " vs " << overall.energy_predicted_ws << " W·s ("
            << std::showpos << overall.energy_diff_pct << std::noshowpos << " %)\n";
  for (const auto& [name, m] : phases)
    human << "  " << std::left << std::setw(22) << name << std::right << " n " << std::setw(5) << m.n << "  bias "
              << m.bias_a << " A, RMSE " << m.rmse_a << " A, corr " << m.correlation << ", energy " << std::showpos
              << m.energy_diff_pct << std::noshowpos << " %\n";
  if (bestLag != lag) human << "  note: lag " << bestLag << " fits better (see lag_scan)\n";
  if (vm.count("out")) human << "wrote " << vm["out"].as<std::string>() << "/validation.json and validation.csv\n";
  if (vm.count("json")) std::cout << j.dump() << "\n";
  return 0;
}

}  // namespace amos::app
