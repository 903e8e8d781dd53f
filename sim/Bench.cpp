#include "sim/Bench.h"

#include <chrono>
#include <ctime>

#include "sim/EnergyObserver.h"
#include "sim/Learning.h"
#include "sim/NeuralController.h"
#include "sim/OpenLoopGait.h"
#include "sim/Trial.h"
#include "energetics/ServoElectrical.h"
#include "sim/Limits.h"

namespace amos::sim {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Process CPU time: counts any helper thread a library might start.
double processCpu() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// The neural controller with its step() timed.
class TimedController : public TrialController {
 public:
  explicit TimedController(const control::ControllerConfig& c) : c_(c) {}
  MotorFrame step(const SensorFrame& s) override {
    const auto t = Clock::now();
    const MotorFrame m = c_.step(s);
    seconds += since(t);
    return m;
  }
  bool reflex() const override { return false; }  // the bench runs its whole duration
  double seconds = 0;

 private:
  NeuralController c_;
};

// The energy observer with its per-period work timed (the physics-step part is in the
// robot's listener time).
class TimedEnergy : public TrialObserver {
 public:
  explicit TimedEnergy(EnergyObserver& e) : e_(e) {}
  void start(const RobotIO& r) override { e_.start(r); }
  void afterPeriod(const RobotIO& r, const SensorFrame& s, const MotorFrame& m) override {
    const auto t = Clock::now();
    e_.afterPeriod(r, s, m);
    seconds += since(t);
  }
  double seconds = 0;

 private:
  EnergyObserver& e_;
};

}  // namespace

nlohmann::json BenchFigures::toJson() const {
  const double n = profile.steps > 0 ? double(profile.steps) : 1.0;
  auto us = [&](double s) { return 1e6 * s / n; };
  const model::StepProfile& p = profile;
  const double parts = p.kinematics_s + p.contact_s + p.actuation_s + p.dynamics_s + p.checks_s + p.listener_s +
                       p.sensors_s + controller_s + energy_obs_s;
  return {{"simulated_s", simulated_s},
          {"wall_s", wall_s},
          {"cpu_s", cpu_s},
          {"real_time_factor", simulated_s / wall_s},
          {"cpu_real_time_factor", simulated_s / cpu_s},
          {"outcome", outcome},
          {"distance_m", distance_m},
          {"step_s", step_s},
          {"physics_steps", profile.steps},
          {"breakdown_us_per_step",
           {{"mechanics", us(p.kinematics_s + p.dynamics_s + p.checks_s)},
            {"mechanics_kinematics", us(p.kinematics_s)},
            {"mechanics_dynamics", us(p.dynamics_s)},
            {"mechanics_checks", us(p.checks_s)},
            {"contact", us(p.contact_s)},
            {"actuation", us(p.actuation_s)},
            {"sensors", us(p.sensors_s)},
            {"controller", us(controller_s)},
            {"energy", us(p.listener_s + energy_obs_s)},
            {"other", us(wall_s - parts)},
            {"total", us(wall_s)}}}};
}

BenchFigures benchTrial(const model::Description& d, const BenchTrialSpec& spec) {
  model::SimOptions so;
  so.obstacle = spec.obstacle;
  so.seed = spec.seed;
  so.noise = spec.noise;
  so.max_step_s = spec.max_step_s;
  so.control_period_s = 1.0 / spec.control_rate_hz;
  control::ControllerConfig cc;
  cc.c = spec.c;
  cc.control_period_s = so.control_period_s;
  cc.bjc_enabled = true;
  cc.rho1_initial = spec.rho1;
  cc.ico.learning = false;

  model::SimRobot robot(d, so);
  EnergyObserver energy(energetics::loadElectricalParams(energetics::defaultParameterFile()));
  TimedEnergy timedEnergy(energy);
  TrialSpec ts;
  ts.time_limit_s = spec.seconds;
  ts.lane_half_width_m = 1e9;  // the bench times a fixed duration, wherever the robot goes
  ts.fall_angle_deg = 180;
  if (spec.energy) {
    energy.attach(robot);
    ts.observers.push_back(&timedEnergy);
  }
  TimedController controller(cc);
  robot.enableProfile(true);
  const auto w0 = Clock::now();
  const double c0 = processCpu();
  const TrialResult r = runTrial(robot, controller, ts);
  BenchFigures f;
  f.cpu_s = processCpu() - c0;
  f.wall_s = since(w0);
  f.simulated_s = robot.time();
  f.distance_m = r.distance_m;
  f.outcome = r.outcome;
  f.profile = robot.profile();
  f.controller_s = controller.seconds;
  f.energy_obs_s = timedEnergy.seconds;
  f.step_s = robot.stepSize();
  return f;
}

BenchFigures benchOpenLoop(const model::Description& d, double seconds, double max_step_s) {
  model::SimOptions so;
  so.max_step_s = max_step_s;
  model::SimRobot robot(d, so);
  OpenLoopGaitParams gp;
  gp.neutral = d.simulation.neutral_command;
  OpenLoopController gait(gp);  // reads every sensor, as a trial does
  TimeLimit limit(seconds);
  const double x0 = robot.trunkPose().x;
  robot.enableProfile(true);
  const auto w0 = Clock::now();
  const double c0 = processCpu();
  runLoop(robot, &gait, {}, limit);
  BenchFigures f;
  f.cpu_s = processCpu() - c0;
  f.wall_s = since(w0);
  f.simulated_s = robot.time();
  f.distance_m = robot.trunkPose().x - x0;
  f.outcome = "completed";
  f.profile = robot.profile();
  f.step_s = robot.stepSize();
  return f;
}

BenchFigures benchLearning(const model::Description& d, double seconds, double max_step_s) {
  LearnSpec ls;
  ls.sim.max_step_s = max_step_s;
  ls.cfg.c = 0.03;
  ls.cfg.control_period_s = 0.1;
  ls.cfg.ico.mu = 0.01;
  ls.sim.obstacle = "step:h=0.08,d=0.75";
  ls.sim.noise = 0.02;
  ls.sim.control_period_s = 0.1;
  ls.max_time_s = seconds;
  ls.cfg.convergence_time_s = 2 * seconds;  // run the whole budget
  const auto w0 = Clock::now();
  const double c0 = processCpu();
  const LearnResult r = runLearning(d, ls);
  BenchFigures f;
  f.cpu_s = processCpu() - c0;
  f.wall_s = since(w0);
  f.simulated_s = r.time_s;
  f.outcome = r.converged ? "converged" : "budget";
  return f;
}

}  // namespace amos::sim
