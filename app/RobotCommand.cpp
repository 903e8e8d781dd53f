// amos robot: the study's controller on the real AMOS II over its serial link.
// amos log:   the current of a robot driven by something else (sensor requests only).
//
// Both run SerialRobot cycles at the control rate (fixed-rate schedule on the monotonic clock)
// with a CurrentLogger row per cycle. Stop: --duration (a number of cycles = duration·rate),
// SIGINT/SIGTERM/SIGHUP (the flag is looked at once per cycle; amos robot then writes the safe
// posture), a disconnect or too many cycles without an answer (exit 1, the log is finished
// and complete up to the last cycle), a log write that fails (the safe posture first, then
// exit 1 naming the records the file holds, issue 33 class 3).
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/BridgeApp.h"
#include "model/Bounds.h"
#include "app/Cli.h"
#include "records/FileSystem.h"
#include "app/ControllerOptions.h"
#include "sim/NeuralController.h"
#include "bridge/CurrentLogger.h"
#include "bridge/SerialRobot.h"
#include "control/MotorMapping.h"
#include "common/Plural.h"
#include "sim/Limits.h"
#include "sim/Loop.h"
#include "world/Gaits.h"

namespace amos::app {

using sim::LoopEnd;
using sim::LoopOptions;
using sim::NeuralController;
using sim::PeriodLimit;
using sim::TrialController;
using sim::Verdict;
using sim::runLoop;
namespace {

// What the controller sees of the real robot. The board reports no joint angles and no
// heading: a joint is taken to be at its last command (a servo that keeps up; only the
// elevator reflex's TC test reads it) and the heading at its reference, so the heading hold
// stays neutral (straight walking, BY_ori = 0, as on the original robot).
SensorFrame controllerView(const SensorFrame& measured, const MotorFrame& last) {
  SensorFrame s = measured;
  for (int m = 0; m < kMotors; ++m)
    if (std::isnan(s.joint[m])) s.joint[m] = control::commandToDegrees(m, last.cmd[m]) * M_PI / 180.0;
  if (std::isnan(s.yaw)) s.yaw = 0.0;
  return s;
}

struct LinkRun {
  std::string stop = "duration";  // duration | signal | disconnected | no-answer | error
  std::string message;
  long cycles = 0;
};

nlohmann::json statsJson(const bridge::SerialRobot& robot) {
  const bridge::SerialRobotStats& st = robot.stats();
  return {{"cycles", st.cycles},
          {"valid", st.valid},
          {"skipped", st.skipped},
          {"skipped_incomplete", st.framer.incomplete},
          {"skipped_too_long", st.framer.too_long},
          {"skipped_no_sync", st.framer.no_sync},
          {"skipped_implausible", st.framer.implausible},
          {"stale_bytes", st.framer.stale_bytes},
          {"bytes_received", st.framer.bytes_received},
          {"overruns", st.overruns},
          {"nan_commands", st.nan_commands}};
}

// The study's controller on what it sees of the real robot (controllerView).
class RobotController : public TrialController {
 public:
  explicit RobotController(const control::ControllerConfig& cfg) : c_(cfg) {}
  MotorFrame step(const SensorFrame& measured) override {
    last_ = c_.step(controllerView(measured, last_));
    return last_;
  }

 private:
  NeuralController c_;
  MotorFrame last_{};  // SerialRobot starts at mid range (all 0)
};

// The link's cycles: --duration (max_cycles; 0: none) and the link's failures as stop words.
class LinkJudge : public PeriodLimit {
 public:
  using PeriodLimit::PeriodLimit;
  Verdict failed(const RobotIO&, const std::exception& e) override {
    if (dynamic_cast<const bridge::DisconnectedError*>(&e)) return {"disconnected", e.what()};
    if (dynamic_cast<const bridge::NoAnswerError*>(&e)) return {"no-answer", e.what()};
    if (dynamic_cast<const bridge::LogWriteError*>(&e)) return {"log-failed", e.what()};
    return {"error", e.what()};
  }
};

// The loop (sim/Loop.h) over the serial robot until --duration, a signal or a failure;
// controller null: nothing is commanded and nothing sensed (amos log).
LinkRun runLink(bridge::SerialRobot& robot, long max_cycles, TrialController* controller) {
  LinkJudge judge(max_cycles);
  LoopOptions lo;
  lo.stop = &StopSignals::flag();
  lo.sense = controller != nullptr;
  const LoopEnd end = runLoop(robot, controller, {}, judge, lo);
  LinkRun r;
  r.cycles = end.periods;
  const std::string& o = end.verdict.outcome;
  if (o == "disconnected" || o == "no-answer" || o == "error" || o == "log-failed") {
    r.stop = o;
    r.message = end.verdict.reason;
  } else if (StopSignals::requested()) {
    r.stop = "signal";
  }
  return r;
}

int report(const std::string& cmd, const std::string& port, const LinkRun& r, const bridge::SerialRobot& robot,
           bridge::CurrentLogger* logger, double rate, bool json, nlohmann::json extra) {
  const bridge::SerialRobotStats& st = robot.stats();
  bridge::CurrentSummary sum;
  if (logger) sum = logger->finish();  // the records on disk, also after a failed write
  const bool logFailed = logger && logger->failed();
  const bool failed = r.stop == "disconnected" || r.stop == "no-answer" || r.stop == "error" || logFailed;
  if (r.stop == "disconnected" || r.stop == "no-answer" || r.stop == "error") {
    std::cerr << "amos " << cmd << ": error: " << (r.stop == "disconnected" ? "the robot disconnected: " : "")
              << r.message << " (after " << amos::plural(st.cycles, "cycle") << ")";
    if (logger && !logFailed)
      std::cerr << "; the log " << logger->path() << " is complete up to there (" << amos::plural(sum.records, "record") << ")";
    std::cerr << "\n";
  }
  // A log that could not be written: what the file holds, exactly (issue 33, class 3); the
  // robot was sent its safe posture first (robotCommand).
  if (logFailed)
    std::cerr << "amos " << cmd << ": error: " << logger->writeError() << " (the run stopped after "
              << amos::plural(st.cycles, "cycle") << (extra.contains("safe_posture") ? "; safe posture " + extra["safe_posture"].get<std::string>() : "")
              << ")\n";
  // Under --json, stdout is the one JSON document and the human lines go to stderr.
  std::ostream& human = json ? std::cerr : std::cout;
  human << std::fixed << std::setprecision(3) << cmd << ": " << amos::plural(st.cycles, "cycle") << " at " << rate << " Hz, "
            << st.valid << " answers valid, " << st.skipped << " skipped (incomplete " << st.framer.incomplete
            << ", too long " << st.framer.too_long << ", no sync " << st.framer.no_sync << ", implausible "
            << st.framer.implausible << "), " << st.overruns << " overruns; stopped by " << r.stop << "\n";
  if (logger) {
    if (sum.measured_records == 0)
      human << "current: not measured (no valid answer from the robot)";
    else
      human << "current: mean " << sum.mean_current_a << " A, peak " << sum.peak_current_a << " A, energy " << sum.energy_ws
            << " W·s over " << sum.duration_s << " s";
    // What is on disk, no more: the records written, the summary only if it was.
    human << "; " << (logFailed ? "the log holds " : "wrote ") << amos::plural(sum.records, "record") << " to " << logger->path();
    if (!logger->summaryPath().empty())
      human << " and its summary " << logger->summaryPath();
    else
      human << "; no summary: " << logger->summaryError();
    human << "\n";
  }
  if (json) {
    nlohmann::json j = {{"command", cmd}, {"port", port}, {"stop", r.stop}, {"message", r.message},
                        {"control_rate_hz", rate}, {"link", statsJson(robot)}};
    if (logger) {
      j["log"] = logger->path();
      j["log_summary"] = bridge::summaryJson(sum);
      j["log_summary_file"] = logger->summaryPath().empty() ? nlohmann::json(nullptr) : nlohmann::json(logger->summaryPath());
      if (logFailed) j["log_error"] = logger->writeError();
    }
    for (auto& [k, v] : extra.items()) j[k] = v;
    std::cout << j.dump() << "\n";
  }
  return failed ? 1 : 0;
}

long cyclesFor(const po::variables_map& vm, double rate, const std::string& cmd) {
  if (!vm.count("duration")) return 0;
  const double d = vm["duration"].as<double>();
  if (!(d > 0 && d <= 1e6)) throw UsageError(cmd + ": --duration must be in (0, 1e6] s");
  return std::max(1L, std::lround(d * rate));
}

}  // namespace

int robotCommand(const std::vector<std::string>& args);
int logCommand(const std::vector<std::string>& args);
const CommandRegistration kRobotRegistration{"robot", "run the controller on the real AMOS II over its serial link",
                                             robotCommand};
const CommandRegistration kLogRegistration{"log", "log the current of an AMOS II driven by something else",
                                           logCommand};

int robotCommand(const std::vector<std::string>& args) {
  po::options_description o("robot options");
  o.add_options()
      ("port", po::value<std::string>(), "serial device (required), e.g. /dev/ttyUSB0 or the path amos emulate printed")
      ("gait", po::value<std::string>(), ("one of " + world::gaitNames(", ") + " (default wave)").c_str())
      ("c", po::value<double>(), "CPG parameter c in (0, 0.19], instead of --gait")
      ("bjc", po::value<std::string>()->default_value("ico"), "ico or off (BJ held at its normal angle)")
      ("rho1", po::value<double>(), "ICO weight rho1 (default 0)")
      ("rho1-file", po::value<std::string>(), "rho1 from a JSON file written by amos learn")
      ("omega", po::value<double>()->default_value(1.0), "factor on rho1")
      ("learning", "keep ICO learning on")
      ("mu", po::value<double>()->default_value(0.01), "ICO learning rate (with --learning)")
      ("control-rate", po::value<double>()->default_value(27.0), "control rate [Hz] (the real robot's serial loop: 27)")
      ("duration", po::value<double>(), "stop after this many seconds (duration·rate cycles); default: until Ctrl-C")
      ("log", po::value<std::string>(), "current log CSV, one record per cycle (+ FILE.summary.json)")
      ("max-skips", po::value<int>()->default_value(54), "fail after this many consecutive cycles without an answer (0: never)")
      ("json", "print a JSON summary as one JSON document on stdout (the human lines go to stderr)");
  addSerialConfigOption(o);
  po::variables_map vm;
  if (!parseOptions("robot", "--port DEV [options]", o, args, vm,
                    "\nCtrl-C (or SIGTERM, SIGHUP) ends the run: servos to the data file's safe posture, log finished, exit 0.\n"
                    "A disconnect or a silent robot ends it with exit 1 and a complete log; a log that cannot be\n"
                    "written (disk full) ends it with the safe posture, exit 1 and the number of records on disk.\n"))
    return 0;
  if (!vm.count("port")) throw UsageError("robot: --port DEV is required");
  const control::ControllerConfig ccfg = controllerConfigFromOptions(vm, "robot");
  const double rate = 1.0 / ccfg.control_period_s;
  const long max_cycles = cyclesFor(vm, rate, "robot");
  const int max_skips = vm["max-skips"].as<int>();
  if (max_skips < 0) throw UsageError("robot: --max-skips must be >= 0");
  const bridge::SerialConfig cfg = serialConfigFromOptions(vm);
  const std::string port = vm["port"].as<std::string>();
  if (vm.count("log")) records::checkCanCreate(vm["log"].as<std::string>());  // before the robot moves

  StopSignals signals;
  bridge::SerialRobotOptions so;
  so.period_s = ccfg.control_period_s;
  so.max_consecutive_skips = max_skips;
  auto robot = bridge::SerialRobot::open(cfg, port, so);
  std::unique_ptr<bridge::CurrentLogger> logger;
  if (vm.count("log")) {
    logger = std::make_unique<bridge::CurrentLogger>(vm["log"].as<std::string>(), cfg);
    robot->setLogger(logger.get());
  }
  RobotController controller(ccfg);
  LinkRun r = runLink(*robot, max_cycles, &controller);
  std::string posture = "not sent (link failed)";
  // A failed log write stops the run, but the link is fine: the robot is stopped safely
  // before anything is reported.
  if (r.stop == "duration" || r.stop == "signal" || r.stop == "log-failed") {
    try {
      robot->safePosture();
      posture = "sent";
    } catch (const std::exception& e) {
      posture = std::string("failed: ") + e.what();
    }
    (vm.count("json") ? std::cerr : std::cout) << "robot: safe posture " << posture << "\n";
  }
  return report("robot", port, r, *robot, logger.get(), rate, vm.count("json") > 0,
                {{"safe_posture", posture}, {"c", ccfg.c}, {"bjc", ccfg.bjc_enabled ? "ico" : "off"},
                 {"rho1", ccfg.rho1_initial}, {"omega", ccfg.ico.omega}});
}

int logCommand(const std::vector<std::string>& args) {
  po::options_description o("log options");
  o.add_options()
      ("port", po::value<std::string>(), "serial device (required)")
      ("log", po::value<std::string>(), "current log CSV (required); cmd_ columns are NaN: nothing is commanded")
      ("duration", po::value<double>(), "stop after this many seconds; default: until Ctrl-C")
      ("rate", po::value<double>()->default_value(27.0), "sensor requests per second [Hz]")
      ("max-skips", po::value<int>()->default_value(54), "fail after this many consecutive cycles without an answer (0: never)")
      ("json", "print a JSON summary as one JSON document on stdout (the human lines go to stderr)");
  addSerialConfigOption(o);
  po::variables_map vm;
  if (!parseOptions("log", "--port DEV --log FILE [options]", o, args, vm,
                    "\nSends sensor requests only (no motor frames) and logs every answer's current.\n"))
    return 0;
  if (!vm.count("port")) throw UsageError("log: --port DEV is required");
  if (!vm.count("log")) throw UsageError("log: --log FILE is required");
  const double rate = vm["rate"].as<double>();
  if (!model::kControlRateHz.contains(rate)) throw UsageError("log: --rate must be in [1, 1000] Hz");
  const long max_cycles = cyclesFor(vm, rate, "log");
  const int max_skips = vm["max-skips"].as<int>();
  if (max_skips < 0) throw UsageError("log: --max-skips must be >= 0");
  const bridge::SerialConfig cfg = serialConfigFromOptions(vm);
  const std::string port = vm["port"].as<std::string>();
  records::checkCanCreate(vm["log"].as<std::string>());

  StopSignals signals;
  bridge::SerialRobotOptions so;
  so.period_s = 1.0 / rate;
  so.max_consecutive_skips = max_skips;
  so.send_motor_frames = false;
  auto robot = bridge::SerialRobot::open(cfg, port, so);
  MotorFrame unknown;
  unknown.cmd.fill(std::numeric_limits<double>::quiet_NaN());
  robot->command(unknown);  // never sent; logged as NaN
  bridge::CurrentLogger logger(vm["log"].as<std::string>(), cfg);
  robot->setLogger(&logger);
  const LinkRun r = runLink(*robot, max_cycles, nullptr);
  return report("log", port, r, *robot, &logger, rate, vm.count("json") > 0, nlohmann::json::object());
}

}  // namespace amos::app
