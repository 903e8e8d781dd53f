#include "energetics/EnergyAccumulator.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace amos::energetics {

const char* jointGroupName(int g) {
  static const char* n[kJointGroups] = {"TC", "CTr", "FTi", "BJ"};
  return (g >= 0 && g < kJointGroups) ? n[g] : "?";
}
const char* legGroupName(int g) {
  if (g == 6) return "BJ";
  return (g >= 0 && g < 6) ? legName(g) : "?";
}

void EnergyAccumulator::add(const StepRecord& r) {
  addModelStep(r);
  sensor_duration_s_ += r.dt_s;
  sensor_energy_ws_ += u_ * r.sensor_current_a * r.dt_s;
}

void EnergyAccumulator::addModelStep(const StepRecord& r) {
  if (!(r.dt_s > 0)) throw std::invalid_argument("EnergyAccumulator::add: dt must be > 0");
  ++steps_;
  duration_s_ += r.dt_s;
  energy_ws_ += u_ * r.bus_current_a * r.dt_s;
  quiescent_ws_ += u_ * r.quiescent_current_a * r.dt_s;
  double regen = r.regen_discarded_a;
  regen_ws_ += u_ * regen * r.dt_s;
  for (int m = 0; m < kMotors; ++m) {
    motor_ws_[m] += u_ * r.supply_current_a[m] * r.dt_s;
    copper_ws_ += r.copper_loss_w[m] * r.dt_s;
    mech_ws_ += r.mech_power_w[m] * r.dt_s;
  }
}

void EnergyAccumulator::addCurrent(double dt_s, double bus_current_a) {
  if (!(dt_s > 0)) throw std::invalid_argument("EnergyAccumulator::addCurrent: dt must be > 0");
  if (!std::isfinite(bus_current_a))
    throw std::invalid_argument("EnergyAccumulator::addCurrent: non-finite current");
  ++steps_;
  duration_s_ += dt_s;
  energy_ws_ += u_ * bus_current_a * dt_s;
}

void EnergyAccumulator::addSensorSample(double dt_s, double sensor_current_a) {
  if (!(dt_s > 0))
    throw std::invalid_argument("EnergyAccumulator::addSensorSample: dt must be > 0");
  sensor_duration_s_ += dt_s;
  sensor_energy_ws_ += u_ * sensor_current_a * dt_s;
}

void EnergyAccumulator::reset() { *this = EnergyAccumulator(u_); }

double specificResistance(double energy_ws, double mg_n, double distance_m) {
  if (!(mg_n > 0)) throw std::invalid_argument("specificResistance: m*g must be > 0");
  if (!(distance_m > 0)) return std::numeric_limits<double>::quiet_NaN();
  return energy_ws / (mg_n * distance_m);
}

TrialSummary EnergyAccumulator::summary(double mg_n, double distance_m) const {
  if (!(mg_n > 0)) throw std::invalid_argument("EnergyAccumulator::summary: m*g must be > 0");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  TrialSummary s;
  s.steps = steps_;
  s.duration_s = duration_s_;
  s.distance_m = distance_m;
  s.mg_n = mg_n;
  s.supply_voltage_v = u_;
  s.speed_m_s = duration_s_ > 0 ? distance_m / duration_s_ : nan;
  s.energy_ws = energy_ws_;
  s.mean_power_w = duration_s_ > 0 ? energy_ws_ / duration_s_ : nan;
  s.mean_current_a = s.mean_power_w / u_;
  s.specific_resistance = specificResistance(energy_ws_, mg_n, distance_m);
  if (sensor_duration_s_ > 0) {
    s.sensor_energy_ws = sensor_energy_ws_;
    s.sensor_mean_current_a = sensor_energy_ws_ / sensor_duration_s_ / u_;
    s.sensor_specific_resistance = specificResistance(sensor_energy_ws_, mg_n, distance_m);
  } else {
    s.sensor_energy_ws = s.sensor_mean_current_a = s.sensor_specific_resistance = nan;
  }
  s.quiescent_energy_ws = quiescent_ws_;
  s.copper_loss_ws = copper_ws_;
  s.mech_energy_ws = mech_ws_;
  s.regen_discarded_ws = regen_ws_;
  double attributed = 0;
  for (int m = 0; m < kMotors; ++m) {
    const double e = motor_ws_[m];
    s.energy_by_motor_ws[m] = e;
    s.energy_by_group_ws[static_cast<int>(motorKind(m))] += e;
    const int leg = motorLeg(m);
    s.energy_by_leg_ws[leg < 0 ? 6 : leg] += e;
    attributed += e;
  }
  // Only SharedBus makes the total differ from the sum of the parts (its clamp); for
  // current-only traces there are no parts. The clamp only ever adds (the bus current is
  // max(0, sum of the parts)), so the difference is >= 0; the total and the parts are sums
  // in different orders, and under the other policies their round-off (~1e-14 of the
  // total) would print as e.g. -2.3e-11 W s. A difference below 1e-9 of the total is that
  // round-off (and no clamp so small matters): 0.
  const double clamp = attributed != 0 ? energy_ws_ - attributed : 0.0;
  const double roundoff = 1e-9 * (std::abs(energy_ws_) + std::abs(attributed));
  s.bus_clamp_ws = std::abs(clamp) <= roundoff ? 0.0 : clamp;
  return s;
}

double fitQuiescentCurrent(const TrialSummary& t, double used_iq, double target_eps) {
  if (!(t.duration_s > 0) || !(t.distance_m > 0) || !(t.mg_n > 0))
    throw std::runtime_error("fitQuiescentCurrent: trial needs duration, distance and m*g > 0");
  const double target_energy = target_eps * t.mg_n * t.distance_m;
  const double without_iq = t.energy_ws - t.supply_voltage_v * kMotors * used_iq * t.duration_s;
  const double iq = (target_energy - without_iq) / (t.supply_voltage_v * kMotors * t.duration_s);
  if (iq < 0)
    throw std::runtime_error(
        "fitQuiescentCurrent: the motors alone use " + std::to_string(without_iq) +
        " W s, more than the target " + std::to_string(target_energy) +
        " W s; the quiescent current cannot absorb the difference (check the motor model)");
  return iq;
}

nlohmann::json toJson(const TrialSummary& s) {
  auto num = [](double v) -> nlohmann::json {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  };
  nlohmann::json j;
  j["steps"] = s.steps;
  j["duration_s"] = num(s.duration_s);
  j["distance_m"] = num(s.distance_m);
  j["mg_n"] = num(s.mg_n);
  j["speed_m_s"] = num(s.speed_m_s);
  j["supply_voltage_v"] = num(s.supply_voltage_v);
  j["energy_ws"] = num(s.energy_ws);
  j["mean_current_a"] = num(s.mean_current_a);
  j["mean_power_w"] = num(s.mean_power_w);
  j["specific_resistance"] = num(s.specific_resistance);
  j["sensor_energy_ws"] = num(s.sensor_energy_ws);
  j["sensor_mean_current_a"] = num(s.sensor_mean_current_a);
  j["sensor_specific_resistance"] = num(s.sensor_specific_resistance);
  j["quiescent_energy_ws"] = num(s.quiescent_energy_ws);
  j["copper_loss_ws"] = num(s.copper_loss_ws);
  j["mech_energy_ws"] = num(s.mech_energy_ws);
  j["regen_discarded_ws"] = num(s.regen_discarded_ws);
  j["bus_clamp_ws"] = num(s.bus_clamp_ws);
  for (int g = 0; g < kJointGroups; ++g)
    j["energy_by_group_ws"][jointGroupName(g)] = num(s.energy_by_group_ws[g]);
  for (int g = 0; g < kLegGroups; ++g)
    j["energy_by_leg_ws"][legGroupName(g)] = num(s.energy_by_leg_ws[g]);
  for (int m = 0; m < kMotors; ++m) j["energy_by_motor_ws"][motorName(m)] = num(s.energy_by_motor_ws[m]);
  return j;
}

nlohmann::json toJson(const StepRecord& r) {
  nlohmann::json j;
  j["t_s"] = r.t_start_s;
  j["dt_s"] = r.dt_s;
  j["bus_current_a"] = r.bus_current_a;
  j["bus_current_end_a"] = r.bus_current_end_a;
  j["power_w"] = r.power_w;
  j["energy_ws"] = r.energy_ws;
  j["quiescent_current_a"] = r.quiescent_current_a;
  j["regen_discarded_a"] = r.regen_discarded_a;
  j["sensor_count"] = r.sensor_count;
  j["sensor_current_a"] = r.sensor_current_a;
  j["max_line_residual_nm"] = r.max_line_residual_nm;
  j["motor_current_a"] = r.motor_current_a;
  j["supply_current_a"] = r.supply_current_a;
  return j;
}

}  // namespace amos::energetics
