#include "sim/EnergyObserver.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "records/JsonFields.h"

namespace amos::sim {

const char* energyResolutionName(EnergyResolution r) {
  return r == EnergyResolution::PhysicsStep ? "step" : "period";
}

EnergyResolution energyResolutionFromName(const std::string& name) {
  if (name == "step") return EnergyResolution::PhysicsStep;
  if (name == "period") return EnergyResolution::ControlPeriod;
  throw std::invalid_argument("energy resolution must be step or period, got '" + name + "'");
}

EnergyObserver::EnergyObserver(const energetics::ElectricalParams& p, const energetics::IntegratorOptions& o,
                               EnergyResolution r)
    : params_(p), opts_(o), resolution_(r), bus_(p, o), acc_(p.supply_voltage_v), adc_rng_(o.noise_seed) {}

EnergyObserver::~EnergyObserver() { detach(); }

void EnergyObserver::attach(model::SimRobot& robot) {
  detach();
  if (resolution_ != EnergyResolution::PhysicsStep) return;
  robot_ = &robot;
  robot.setStepListener([this](double h, const model::ServoOutput& o) { addPhysicsStep(h, o); });
}

void EnergyObserver::detach() {
  if (robot_) robot_->setStepListener({});
  robot_ = nullptr;
}

void EnergyObserver::reset(double t0_s) {
  bus_.reset(t0_s);
  acc_.reset();
  adc_rng_.seed(opts_.noise_seed);
  period_charge_as_ = period_time_s_ = period_end_current_a_ = 0;
  period_steps_ = 0;
  physics_steps_ = periods_ = 0;
  max_line_residual_nm_ = 0;
  last_ = EnergyPeriod{};
}

void EnergyObserver::start(const RobotIO& robot) {
  if (resolution_ == EnergyResolution::PhysicsStep && static_cast<const RobotIO*>(robot_) != &robot)
    throw std::logic_error("EnergyObserver: attach(robot) before the trial (physics-step resolution)");
  reset(robot.time());
}

void EnergyObserver::addRecord(const energetics::StepRecord& r) {
  acc_.addModelStep(r);  // the ADC is sampled per control period, in endPeriod()
  period_charge_as_ += r.bus_current_a * r.dt_s;
  period_time_s_ += r.dt_s;
  period_end_current_a_ = r.bus_current_end_a;
  ++period_steps_;
  if (r.max_line_residual_nm > max_line_residual_nm_) max_line_residual_nm_ = r.max_line_residual_nm;
}

void EnergyObserver::addPhysicsStep(double h, const model::ServoOutput& o) {
  energetics::PeriodInput in;
  in.duty = o.duty;
  in.omega_rad_s = o.omega;
  in.torque_nm = o.torque;
  in.has_torque = true;
  addRecord(bus_.step(in, h));
  ++physics_steps_;
}

const EnergyPeriod& EnergyObserver::endPeriod(double dt_s, const ServoSample& sample) {
  if (resolution_ == EnergyResolution::ControlPeriod) addRecord(bus_.step(sample, dt_s));
  if (!(period_time_s_ > 0))
    throw std::logic_error("EnergyObserver: a control period without bus steps (is the observer attached?)");
  EnergyPeriod p;
  p.dt_s = period_time_s_;
  p.bus_current_a = period_charge_as_ / period_time_s_;
  p.power_w = params_.supply_voltage_v * p.bus_current_a;
  const double sampled =
      opts_.sensor_sampling == energetics::IntegratorOptions::SensorSampling::PeriodEnd ? period_end_current_a_
                                                                                        : p.bus_current_a;
  p.adc_count = bus_.sensor().encode(sampled, adc_rng_);
  p.sensor_current_a = bus_.sensor().decode(p.adc_count);
  acc_.addSensorSample(p.dt_s, p.sensor_current_a);
  p.energy_ws = acc_.energy();
  p.bus_steps = period_steps_;
  last_ = p;
  ++periods_;
  period_charge_as_ = period_time_s_ = 0;
  period_steps_ = 0;
  return last_;
}

void EnergyObserver::afterPeriod(const RobotIO& robot, const SensorFrame&, const MotorFrame&) {
  endPeriod(robot.controlPeriod(), robot.servoSample());
}

std::vector<std::string> EnergyObserver::logNames() const {
  return {"supply_current_a", "current_adc", "sensor_current_a", "power_w", "energy_ws"};
}

std::vector<double> EnergyObserver::logValues() const {
  return {last_.bus_current_a, static_cast<double>(last_.adc_count), last_.sensor_current_a, last_.power_w,
          last_.energy_ws};
}

void EnergyObserver::summarize(const model::SimRobot& robot, const TrialResult& result, nlohmann::json& j) const {
  const energetics::TrialSummary s = summary(robot.weight(), result.distance_m);
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  j["energy_ws"] = num(s.energy_ws);
  j["mean_current_a"] = num(s.mean_current_a);
  j["mean_power_w"] = num(s.mean_power_w);
  j["specific_resistance"] = num(s.specific_resistance);
  nlohmann::json e = energetics::toJson(s);
  // Each fact once (docs/results.md): the trial's time, distance and speed, and the energy
  // figures just written, live at the top level; "energetics" keeps what only it knows.
  for (const char* k : {"duration_s", "distance_m", "speed_m_s", "energy_ws", "mean_current_a", "mean_power_w",
                        "specific_resistance"})
    e.erase(k);
  e["resolution"] = energyResolutionName(resolution_);
  e["integrator"] = energetics::busIntegratorName(bus_.integratorUsed());  // what ran, not what was asked
  e["physics_steps"] = physics_steps_;
  e["control_periods"] = periods_;
  e["max_line_residual_nm"] = max_line_residual_nm_;
  e["quiescent_current_a"] = params_.quiescent_current_a;
  e["regen_policy"] = energetics::regenPolicyName(params_.regen);
  e["parameters"] = params_.origin;
  j["energetics"] = e;
}

std::string energyHelp() {
  return "Energy (every trial): the 19 servos' supply current on the 5 V bus is integrated at every physics\n"
         "step (docs/energetics.md; parameters in data/servo_electrical.json, the board quiescent current\n"
         "fitted with `amos calibrate-energy`). Summary: energy_ws = P_t = integral of U*I dt, mean_current_a,\n"
         "mean_power_w, specific_resistance = P_t/(m*g*distance_m) with m*g of the model, and 'energetics'\n"
         "(what the ZAP 25 sensor would report, energy by joint group TC/CTr/FTi/BJ, by leg and by motor).\n"
         "Time series: supply_current_a (period mean), current_adc (ZAP 25 8-bit count at the period's end),\n"
         "sensor_current_a (decoded count), power_w, energy_ws (cumulative).\n"
         "The fit reproduces the real robot's epsilon = 23.6 for --gait wave --distance 1 at its 27 Hz loop\n"
         "(--control-rate 27); at the default 10 Hz the robot walks ~2.9x slower and epsilon is ~59.\n";
}

void printEnergyLine(std::ostream& out, const nlohmann::json& j) {
  auto get = [&](const char* k) { return records::numberOr(j, k); };
  const auto flags = out.flags();
  const auto prec = out.precision();
  out << std::fixed << std::setprecision(1) << "energy " << get("energy_ws") << " W s, mean current "
      << std::setprecision(3) << get("mean_current_a") << " A, mean power " << get("mean_power_w")
      << " W, specific resistance " << get("specific_resistance") << "\n";
  out.flags(flags);
  out.precision(prec);
}

}  // namespace amos::sim
