#include "energetics/ServoElectrical.h"
#include "common/ParseJson.h"
#include "common/ReadFile.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/DataDir.h"


namespace amos::energetics {

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

}  // namespace

ServoConstants deriveServoConstants(const ServoDatasheet& ds, double u, double extra_ratio,
                                    double extra_eff) {
  auto fail = [](const std::string& what) {
    throw std::runtime_error("servo electrical parameters inconsistent: " + what);
  };
  if (!(u > 0)) fail("supply voltage must be > 0");
  if (!(ds.stall_torque_nm > 0)) fail("stall torque must be > 0");
  if (!(ds.no_load_speed_rad_s > 0)) fail("no-load speed must be > 0");
  if (!(ds.stall_current_a > ds.no_load_current_a))
    fail("stall current must exceed the no-load current");
  if (!(ds.no_load_current_a >= ds.idle_current_a && ds.idle_current_a >= 0))
    fail("need no-load current >= idle current >= 0");
  if (!(ds.gear_ratio >= 1)) fail("gear ratio must be >= 1");
  if (!(ds.winding_inductance_h > 0)) fail("winding inductance must be > 0");
  if (!(extra_ratio > 0) || !(extra_eff > 0 && extra_eff <= 1))
    fail("extra gear needs ratio > 0 and efficiency in (0, 1]");

  ServoConstants c;
  c.supply_voltage_v = u;
  c.resistance_ohm = u / ds.stall_current_a;
  c.inductance_h = ds.winding_inductance_h;
  c.stall_current_a = ds.stall_current_a;
  c.friction_current_a = ds.no_load_current_a - ds.idle_current_a;
  // No load at d = 1: U = R*i0 + K*omega0.
  const double k_servo = (u - c.resistance_ohm * c.friction_current_a) / ds.no_load_speed_rad_s;
  // Stall at d = 1: tau_stall = eta*K*(I_stall - i0).
  const double eta_servo =
      ds.stall_torque_nm / (k_servo * (ds.stall_current_a - c.friction_current_a));
  if (!(eta_servo > 0 && eta_servo <= 1.0))
    fail("derived gearbox efficiency " + num(eta_servo) +
         " is not in (0, 1]: stall torque * no-load speed (" +
         num(ds.stall_torque_nm * ds.no_load_speed_rad_s) +
         " W) needs more electrical power; raise stall_current_a");
  c.emf_constant_joint = k_servo * extra_ratio;
  c.gear_ratio = ds.gear_ratio * extra_ratio;
  c.motor_emf_constant = k_servo / ds.gear_ratio;
  c.gear_efficiency = eta_servo * extra_eff;
  c.stall_torque_nm = ds.stall_torque_nm * extra_ratio * extra_eff;
  c.no_load_speed_rad_s = ds.no_load_speed_rad_s / extra_ratio;
  c.time_constant_s = c.inductance_h / c.resistance_ohm;
  return c;
}

const char* regenPolicyName(RegenPolicy p) {
  switch (p) {
    case RegenPolicy::Dissipate: return "dissipate";
    case RegenPolicy::SharedBus: return "shared_bus";
    case RegenPolicy::Recover: return "recover";
  }
  return "?";
}

RegenPolicy regenPolicyFromName(const std::string& n) {
  if (n == "dissipate") return RegenPolicy::Dissipate;
  if (n == "shared_bus") return RegenPolicy::SharedBus;
  if (n == "recover") return RegenPolicy::Recover;
  throw std::invalid_argument("unknown regeneration policy '" + n +
                              "' (dissipate, shared_bus, recover)");
}

ServoConstants ElectricalParams::legServo() const {
  return deriveServoConstants(servo, supply_voltage_v, 1.0, 1.0);
}
ServoConstants ElectricalParams::backboneServo() const {
  return deriveServoConstants(servo, supply_voltage_v, bj_extra_gear_ratio,
                              bj_extra_gear_efficiency);
}

std::string defaultParameterFile() { return amos::dataDir() + "/servo_electrical.json"; }

// ---------------------------------------------------------------------------------------
// Loader

namespace {

class Reader {
 public:
  explicit Reader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw std::runtime_error(origin_ + ": field '" + field + "': " + what);
  }

  const nlohmann::json& object(const nlohmann::json& parent, const std::string& key,
                               const std::string& path) const {
    if (!parent.is_object()) fail(path, "parent is not a JSON object");
    auto it = parent.find(key);
    if (it == parent.end()) fail(path, "missing");
    if (!it->is_object()) fail(path, "must be a JSON object");
    return *it;
  }

  // A parameter: {"value": <number>, "source": "...", ...}. lo/hi are inclusive unless
  // the open flags say otherwise.
  double value(const nlohmann::json& parent, const std::string& key, const std::string& path,
               double lo, double hi, bool lo_open = false, bool hi_open = false) const {
    const nlohmann::json& o = object(parent, key, path);
    auto v = o.find("value");
    if (v == o.end()) fail(path + ".value", "missing");
    if (!v->is_number()) fail(path + ".value", "must be a number, got " + v->dump());
    const double x = v->get<double>();
    if (!std::isfinite(x)) fail(path + ".value", "must be finite");
    const bool below = lo_open ? !(x > lo) : !(x >= lo);
    const bool above = hi_open ? !(x < hi) : !(x <= hi);
    if (below || above)
      fail(path + ".value", "out of range " + std::string(lo_open ? "(" : "[") + num(lo) + ", " +
                                num(hi) + (hi_open ? ")" : "]") + ", got " + num(x));
    auto s = o.find("source");
    if (s == o.end() || !s->is_string() || s->get<std::string>().empty())
      fail(path + ".source", "missing: every value needs a note on where it comes from");
    return x;
  }

  std::string text(const nlohmann::json& parent, const std::string& key,
                   const std::string& path) const {
    const nlohmann::json& o = object(parent, key, path);
    auto v = o.find("value");
    if (v == o.end()) fail(path + ".value", "missing");
    if (!v->is_string()) fail(path + ".value", "must be a string, got " + v->dump());
    return v->get<std::string>();
  }

 private:
  std::string origin_;
};

}  // namespace

ElectricalParams parseElectricalParams(const nlohmann::json& j, const std::string& origin) {
  Reader r(origin);
  if (!j.is_object()) r.fail("(top level)", "must be a JSON object");
  ElectricalParams p;
  p.origin = origin;
  p.supply_voltage_v = r.value(j, "supply_voltage_v", "supply_voltage_v", 0, 48, true);

  const auto& s = r.object(j, "servo", "servo");
  ServoDatasheet& d = p.servo;
  d.stall_torque_nm = r.value(s, "stall_torque_nm", "servo.stall_torque_nm", 0, 100, true);
  d.no_load_speed_rad_s =
      r.value(s, "no_load_speed_rad_s", "servo.no_load_speed_rad_s", 0, 100, true);
  d.stall_current_a = r.value(s, "stall_current_a", "servo.stall_current_a", 0, 100, true);
  d.no_load_current_a =
      r.value(s, "no_load_current_a", "servo.no_load_current_a", 0, d.stall_current_a, false, true);
  d.idle_current_a =
      r.value(s, "idle_current_a", "servo.idle_current_a", 0, d.no_load_current_a);
  d.gear_ratio = r.value(s, "gear_ratio", "servo.gear_ratio", 1, 1e5);
  d.winding_inductance_h =
      r.value(s, "winding_inductance_h", "servo.winding_inductance_h", 0, 1, true);

  const auto& b = r.object(j, "board", "board");
  p.quiescent_current_a =
      r.value(b, "quiescent_current_a", "board.quiescent_current_a", 0, 1);

  const auto& bj = r.object(j, "backbone", "backbone");
  p.bj_extra_gear_ratio =
      r.value(bj, "extra_gear_ratio", "backbone.extra_gear_ratio", 0, 100, true);
  p.bj_extra_gear_efficiency =
      r.value(bj, "extra_gear_efficiency", "backbone.extra_gear_efficiency", 0, 1, true);

  const auto& br = r.object(j, "bridge", "bridge");
  const std::string pwm = r.text(br, "pwm", "bridge.pwm");
  if (pwm != "sign_magnitude")
    r.fail("bridge.pwm.value", "only 'sign_magnitude' is modelled, got '" + pwm + "'");
  const std::string regen = r.text(br, "regen_policy", "bridge.regen_policy");
  try {
    p.regen = regenPolicyFromName(regen);
  } catch (const std::invalid_argument& e) {
    r.fail("bridge.regen_policy.value", e.what());
  }

  const auto& cs = r.object(j, "current_sensor", "current_sensor");
  p.sensor.adc_bits =
      static_cast<int>(r.value(cs, "adc_bits", "current_sensor.adc_bits", 1, 16));
  if (static_cast<double>(p.sensor.adc_bits) != cs["adc_bits"]["value"].get<double>())
    r.fail("current_sensor.adc_bits.value", "must be an integer");
  p.sensor.vref_v = r.value(cs, "vref_v", "current_sensor.vref_v", 0, 50, true);
  p.sensor.offset_v = r.value(cs, "offset_v", "current_sensor.offset_v", 0, p.sensor.vref_v);
  p.sensor.sensitivity_v_per_a =
      r.value(cs, "sensitivity_v_per_a", "current_sensor.sensitivity_v_per_a", 0, 10, true);
  p.sensor.noise_counts_sd =
      r.value(cs, "noise_counts_sd", "current_sensor.noise_counts_sd", 0, 100);

  const auto& pl = r.object(j, "position_loop", "position_loop");
  p.position_loop.gain_per_rad =
      r.value(pl, "gain_per_rad", "position_loop.gain_per_rad", 0, 1e4, true);

  // The datasheet figures must make a physical motor (efficiency <= 1 etc.).
  try {
    (void)p.legServo();
    (void)p.backboneServo();
  } catch (const std::runtime_error& e) {
    r.fail("servo", e.what());
  }
  return p;
}

ElectricalParams loadElectricalParams(const std::string& path) {
  const std::string text = readFileLimited(path, kJsonFileLimit);
  nlohmann::json j;
  try {
    j = parseJson(text, path);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e400
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
  return parseElectricalParams(j, path);
}

// ---------------------------------------------------------------------------------------

double ServoElectricalModel::steadySupplyCurrent(double duty, double omega, RegenPolicy p) const {
  const double ib = bridgeCurrent(duty, steadyCurrent(duty, omega));
  return iq_ + (p == RegenPolicy::Recover ? ib : std::max(0.0, ib));
}

double ServoElectricalModel::jointTorqueFromCurrent(double i, double omega) const {
  const double k = c_.emf_constant_joint, i0 = c_.friction_current_a;
  double net;  // current left for torque after friction
  if (std::abs(omega) > 1e-9) {
    net = i - (omega > 0 ? i0 : -i0);  // kinetic friction opposes motion
  } else if (std::abs(i) <= i0) {
    net = 0;  // static friction holds it
  } else {
    net = i - (i > 0 ? i0 : -i0);
  }
  const double shaft = k * net;  // joint-referred, before gear losses
  const bool motor_drives = shaft * omega >= 0;
  return motor_drives ? shaft * c_.gear_efficiency : shaft / c_.gear_efficiency;
}

}  // namespace amos::energetics
