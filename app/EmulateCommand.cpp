// amos emulate: a virtual AMOS II on a pseudo-terminal, backed by the Simbody model.
//
// The host's motor frames drive the model's servos; each sensor request is answered with the
// model's sensors and the ZAP 25 reading of the servo current model (energetics::ServoBus,
// ADC-quantised), as the real robot's board would. Pacing (--pacing):
//   realtime  (default) the model runs continuously, one control period per period of wall
//             time, with the latest motor command, as the real servos do; a request is answered
//             at once from the last completed period.
//   lockstep  one control period per sensor request: the request is answered from the state
//             the model is in, then the model advances one period with the latest command
//             (the real robot's order: the sample is taken when the request arrives, the servos
//             then run on the new command). Deterministic for a given byte stream.
// The ground-truth log (--log) has one row per answered request.
// Not a configuration of sim/Loop.h: the model here serves a host instead of running a
// controller, so its period is command -> advance -> sense (an answer is the state after the
// period, read with the period's noise draws), and in lockstep the period is run from the
// responder's callbacks (a sensor request, a motor frame), not by a loop of its own.
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>

#include "app/BridgeApp.h"
#include "model/Bounds.h"
#include "app/Cli.h"
#include "common/Plural.h"
#include "experiments/OwnedLink.h"
#include "records/NoFollow.h"
#include "bridge/Responder.h"
#include "bridge/SerialPort.h"
#include "energetics/ServoBus.h"
#include "model/Obstacles.h"
#include "model/SimRobot.h"
#include "world/Obstacles.h"

namespace amos::app {
namespace {

double wallSeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// What one answer reports: the model after its last completed period.
struct ModelSnapshot {
  SensorFrame sensors{};
  TrunkPose pose{};
  long steps = 0;
  double model_t_s = 0;
  double current_a = 0;       // bus current at the period's end (what the ADC samples)
  double current_mean_a = 0;  // period mean
  int adc = 128;
};

class EmulatedRobot : public bridge::RobotBackend {
 public:
  // neutral: the commands until the host's first motor frame (the model's neutral posture).
  EmulatedRobot(RobotIO& sim, const std::array<double, kMotors>& neutral, energetics::ServoBus& bus,
                const bridge::SerialConfig& cfg, bool lockstep, const std::string& log_path)
      : sim_(sim), bus_(bus), cfg_(cfg), lockstep_(lockstep), t0_(wallSeconds()) {
    // Start: the model standing in its initial posture, the commands at the model's neutral.
    cmd_.cmd = neutral;
    snap_.sensors = sim_.sense();
    snap_.pose = sim_.trunkPose();
    snap_.model_t_s = sim_.time();
    const energetics::StepRecord r = bus_.step(energetics::PeriodInput{}, sim_.controlPeriod());  // idle bus
    snap_.current_a = r.bus_current_end_a;
    snap_.current_mean_a = r.bus_current_a;
    snap_.adc = r.sensor_count;
    if (!log_path.empty()) {
      records::openOutput(log_, log_path);  // not through a link
      log_ << "request,wall_s,model_t_s,model_steps,motor_frames,current_a,current_mean_a,current_adc,"
              "x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad\n";
      log_.flush();
    }
  }

  // The host's servo commands (trim included) back to the joint commands: the trim of the
  // data file compensates the real servos' mounting, so the joint does what the controller
  // meant by m = m' - trim.
  void onMotorCommands(const MotorFrame& m) override {
    if (lockstep_) catchUp();
    std::lock_guard<std::mutex> lk(mu_);
    for (int i = 0; i < kMotors; ++i) cmd_.cmd[i] = std::clamp(m.cmd[i] - cfg_.motors[i].trim, -1.0, 1.0);
    ++frames_;
  }

  SensorFrame currentSensorFrame() override {
    if (lockstep_) catchUp();
    std::lock_guard<std::mutex> lk(mu_);
    answered_ = snap_;
    answered_frames_ = frames_;
    return answered_.sensors;
  }

  void adjustRawSensors(bridge::RawSensors& raw) override {
    raw[cfg_.current.channel - 1] = static_cast<std::uint8_t>(answered_.adc);
    ++requests_;
    if (lockstep_) owed_ = true;  // advance after the answer is out (catchUp)
    if (log_.is_open()) {
      const ModelSnapshot& s = answered_;
      char buf[320];
      const double wall = wallSeconds() - t0_;
      std::snprintf(buf, sizeof(buf), "%llu,%.6f,%.6f,%ld,%llu,%.6f,%.6f,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n",
                    static_cast<unsigned long long>(requests_), wall, s.model_t_s, s.steps,
                    static_cast<unsigned long long>(answered_frames_), s.current_a, s.current_mean_a, s.adc, s.pose.x,
                    s.pose.y, s.pose.z, s.pose.roll, s.pose.pitch, s.pose.yaw);
      log_ << buf;
      if (wall - last_flush_ >= 1.0 || requests_ == 1) {
        log_.flush();
        last_flush_ = wall;
      }
    }
  }

  // Lockstep: the period owed since the last answer.
  void catchUp() {
    if (!owed_) return;
    owed_ = false;
    stepModel();
  }

  // One control period of the model with the latest command.
  void stepModel() {
    MotorFrame c;
    {
      std::lock_guard<std::mutex> lk(mu_);
      c = cmd_;
    }
    sim_.command(c);
    sim_.advance();
    const energetics::StepRecord r = bus_.step(sim_.servoSample(), sim_.controlPeriod());
    ModelSnapshot s;
    s.sensors = sim_.sense();
    s.sensors.current_a = r.sensor_current_a;
    s.pose = sim_.trunkPose();
    s.model_t_s = sim_.time();
    s.current_a = r.bus_current_end_a;
    s.current_mean_a = r.bus_current_a;
    s.adc = r.sensor_count;
    std::lock_guard<std::mutex> lk(mu_);
    s.steps = snap_.steps + 1;
    snap_ = s;
  }

  // Realtime: one period per period of wall time until stop; a period the model could not
  // keep up with is made up at once, more than 5 behind re-anchors the clock (counted).
  void runRealtime(const std::atomic<bool>& stop) {
    const double period = sim_.controlPeriod();
    double next = wallSeconds() + period;
    while (!stop.load()) {
      const double left = next - wallSeconds();
      if (left > 0) std::this_thread::sleep_for(std::chrono::duration<double>(std::min(left, 0.05)));
      if (wallSeconds() < next) continue;
      stepModel();
      next += period;
      if (wallSeconds() - next > 5 * period) {
        next = wallSeconds() + period;
        ++overruns_;
      }
    }
  }

  void finish() {
    if (log_.is_open()) log_.close();
  }
  ModelSnapshot snapshot() {
    std::lock_guard<std::mutex> lk(mu_);
    return snap_;
  }
  std::uint64_t overruns() const { return overruns_.load(); }

 private:
  RobotIO& sim_;
  energetics::ServoBus& bus_;
  const bridge::SerialConfig& cfg_;
  bool lockstep_;
  double t0_;
  std::mutex mu_;
  MotorFrame cmd_{};
  ModelSnapshot snap_, answered_;
  std::uint64_t frames_ = 0, answered_frames_ = 0, requests_ = 0;
  std::atomic<std::uint64_t> overruns_{0};
  bool owed_ = false;
  std::ofstream log_;
  double last_flush_ = 0;
};

}  // namespace

int emulateCommand(const std::vector<std::string>& args);
const CommandRegistration kEmulateRegistration{"emulate", "a virtual AMOS II on a pseudo-terminal (Simbody model)",
                                               emulateCommand};

int emulateCommand(const std::vector<std::string>& args) {
  po::options_description o("emulate options");
  o.add_options()
      ("pacing", po::value<std::string>()->default_value("realtime"), "realtime (the model runs continuously) or lockstep (one control period per sensor request)")
      ("control-rate", po::value<double>()->default_value(27.0), "the model's control period is 1/HZ (use the host's rate)")
      ("obstacle", po::value<std::string>()->default_value("none"), "obstacle SPEC (as amos trial)")
      ("seed", po::value<unsigned long long>()->default_value(1), "seed of the sensor noise and of the faults")
      ("noise", po::value<double>(), "uniform sensor noise amplitude (default: the description's)")
      ("link", po::value<std::string>(), "also make PATH a symbolic link to the pty slave (removed at exit)")
      ("log", po::value<std::string>(), "ground-truth CSV: one row per answered request (model current, ADC count, trunk pose)")
      ("description", po::value<std::string>(), "robot description JSON (default: data/amos2.json)")
      ("electrical", po::value<std::string>(), "servo electrical parameters (default: data/servo_electrical.json)");
  addSerialConfigOption(o);
  addFaultOptions(o);
  po::variables_map vm;
  if (!parseOptions("emulate", "[options]", o, args, vm,
                    "\nPrints the pty slave's path as its first stdout line and serves until SIGINT/SIGTERM/SIGHUP\n"
                    "(or the disconnect fault). Statistics go to stderr at the end.\n" +
                        faultHelp() + "\n" + world::obstacleHelp()))
    return 0;
  const std::string pacing = vm["pacing"].as<std::string>();
  if (pacing != "realtime" && pacing != "lockstep")
    throw UsageError("emulate: --pacing must be realtime or lockstep, got '" + pacing + "'");
  const double rate = vm["control-rate"].as<double>();
  if (!model::kControlRateHz.contains(rate)) throw UsageError("emulate: --control-rate must be in " + std::string(model::kControlRateHz.text));
  const auto seed = vm["seed"].as<unsigned long long>();
  const bridge::FaultInjection faults = faultsFromOptions(vm, static_cast<std::uint32_t>(seed), "emulate");
  model::SimOptions so;
  so.control_period_s = 1.0 / rate;
  so.obstacle = vm["obstacle"].as<std::string>();
  so.seed = seed;
  if (vm.count("noise")) {
    so.noise = vm["noise"].as<double>();
    if (!model::kSensorNoise.contains(so.noise)) throw UsageError("emulate: --noise must be in " + std::string(model::kSensorNoise.text));
  }
  const model::Description desc = model::loadDescription(
      vm.count("description") ? vm["description"].as<std::string>() : model::defaultDescriptionPath());
  try {
    model::makeTerrain(so.obstacle, desc.trunk.length / 2);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("emulate: --obstacle: ") + e.what());
  }
  const bridge::SerialConfig cfg = serialConfigFromOptions(vm);
  const energetics::ElectricalParams ep = energetics::loadElectricalParams(
      vm.count("electrical") ? vm["electrical"].as<std::string>() : energetics::defaultParameterFile());

  model::SimRobot sim(desc, so);
  energetics::ServoBus bus(ep);
  const bool lockstep = pacing == "lockstep";
  EmulatedRobot robot(sim, desc.simulation.neutral_command, bus, cfg, lockstep, vm.count("log") ? vm["log"].as<std::string>() : "");

  StopSignals signals;
  bridge::Pty pty;
  std::unique_ptr<OwnedLink> link;
  if (vm.count("link")) link = std::make_unique<OwnedLink>(vm["link"].as<std::string>(), pty.slavePath());
  bridge::ProtocolResponder responder(pty.takeMaster(), cfg, robot, faults);
  std::thread model_thread;
  std::atomic<bool> stop_model{false};
  std::string error;
  // A thread the system refuses (ulimit -u, no memory for a stack) ends the emulator through
  // its normal end, before the device is announced: the link removed, the log finished, exit 1.
  if (!lockstep) {
    try {
      model_thread = std::thread([&] {
        try {
          robot.runRealtime(stop_model);
        } catch (const std::exception& e) {
          std::cerr << "amos emulate: model stopped: " << e.what() << "\n";
          StopSignals::flag().store(true);
        }
      });
    } catch (const std::system_error& e) {
      error = std::string("cannot start the model thread: ") + e.what() +
              " (the limit of processes and threads, ulimit -u, or memory is exhausted; --pacing lockstep needs no thread)";
    }
  }
  if (error.empty()) std::cout << pty.slavePath() << std::endl;  // first line, flushed: the device to open
  bool line_closed = false;
  try {
    while (error.empty() && !StopSignals::requested()) {
      if (!responder.serviceOnce(0.005)) {
        line_closed = true;
        break;
      }
      if (lockstep) robot.catchUp();
    }
  } catch (const std::exception& e) {
    error = e.what();
  }
  stop_model.store(true);
  if (model_thread.joinable()) model_thread.join();
  robot.finish();
  if (link) link->remove();  // only while it is still this emulator's link

  const bridge::ResponderStats st = responder.stats();
  const ModelSnapshot s = robot.snapshot();
  std::cerr << "amos emulate: " << (line_closed ? "line closed (disconnect fault)" : StopSignals::requested() ? "stopped by signal" : "stopped")
            << "; requests " << st.requests << ", answers " << st.answers_sent << ", motor frames " << st.motor_frames
            << ", rejected frame candidates " << st.rejected_motor_candidates << ", garbage bytes " << st.garbage_bytes
            << "; injected: noise bytes " << st.noise_bytes_injected << ", dropped answer bytes " << st.answer_bytes_dropped
            << ", delayed " << st.answers_delayed << ", silenced " << st.answers_silenced << ", lost host bytes "
            << st.rx_bytes_dropped << "; model " << s.steps << " periods, trunk at x = " << s.pose.x << " m"
            << (robot.overruns() ? ", model re-anchored " + amos::plural(robot.overruns(), "time") : "") << "\n";
  if (!error.empty()) {
    std::cerr << "amos emulate: error: " << error << "\n";
    return 1;
  }
  return 0;
}

}  // namespace amos::app
