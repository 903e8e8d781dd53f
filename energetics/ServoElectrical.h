// Electrical model of one AMOS II servo: a DC motor behind a gearbox, driven by the
// position-control board's H-bridge (sign-magnitude PWM) from the U = 5 V bus.
//
// Everything is joint-referred unless a name says "motor": omega is the joint speed,
// torque the joint torque, K = k_e * N the back-EMF constant seen at the joint.
//
//   averaged armature circuit   L di/dt = d*U - R*i - K*omega        (d = PWM duty in [-1, 1])
//   supply current (bridge)     i_bridge = d*i                        (sign-magnitude, lossless)
//   servo supply current        I = I_q + i_bridge  (regeneration: see RegenPolicy)
//   torque                      tau = eta^(+-1) * K * (i - i0*sgn)    (i0: no-load current)
//
// With d = 1 the steady state of this circuit reproduces the Simbody model's torque-speed
// line tau = tau_stall*(d - omega/omega0) exactly (same stall torque, same no-load speed);
// docs/energetics.md gives the derivation and the small mismatch for |d| < 1.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "robot/RobotIO.h"

namespace amos::energetics {

// Datasheet-like figures of the hobby servo (at the supply voltage U).
struct ServoDatasheet {
  double stall_torque_nm = 2.9;        // joint torque at d = 1, omega = 0
  double no_load_speed_rad_s = 6.16;   // joint speed at d = 1, no load (0.17 s / 60 deg)
  double stall_current_a = 6.0;        // current at stall, d = 1 (servo total)
  double no_load_current_a = 0.35;     // current running free at d = 1 (servo total)
  double idle_current_a = 0.015;       // datasheet idle current, standing still (electronics)
  double gear_ratio = 227.0;           // motor turns per output turn (as data/amos2.json)
  double winding_inductance_h = 3.0e-4;
};

// Constants of one servo channel derived from the datasheet (see deriveServoConstants).
struct ServoConstants {
  double supply_voltage_v = 0;     // U
  double resistance_ohm = 0;       // R = U / I_stall (winding + bridge on-resistance)
  double inductance_h = 0;         // L
  double emf_constant_joint = 0;   // K = k_e*N [V s/rad] = [N m/A] at the joint
  double motor_emf_constant = 0;   // k_e = k_t [V s/rad] at the motor shaft
  double gear_ratio = 0;           // N (total, incl. the backbone's extra x3 gear)
  double gear_efficiency = 0;      // eta (total)
  double friction_current_a = 0;   // i0 = I_no_load - I_idle: current that overcomes friction
  double stall_torque_nm = 0;      // tau_stall of the torque-speed line
  double no_load_speed_rad_s = 0;  // omega0 of the torque-speed line
  double stall_current_a = 0;      // U / R
  double time_constant_s = 0;      // L / R
};

// Derives R, K, eta, i0, ... from the datasheet; for the backbone joint pass its extra
// gear (ratio 3, efficiency 1: 8.7 N m, omega0/3). Throws std::runtime_error when the
// figures are inconsistent (e.g. a derived gearbox efficiency above 1).
ServoConstants deriveServoConstants(const ServoDatasheet& ds, double supply_voltage_v,
                                    double extra_gear_ratio = 1.0,
                                    double extra_gear_efficiency = 1.0);

// What happens to current an overrunning motor pushes back into the supply (d*i < 0).
enum class RegenPolicy {
  Dissipate,  // default: each servo's bridge current is clamped at >= 0 (burnt in the servo)
  SharedBus,  // returned current feeds the other servos on the bus; the bus total is >= 0
  Recover,    // signed, the battery takes it back (analysis only, not physical for AMOS II)
};
const char* regenPolicyName(RegenPolicy p);
RegenPolicy regenPolicyFromName(const std::string& name);  // throws std::invalid_argument

// The ZAP 25 Hall sensor behind an ADC: I = (count*vref/2^bits - offset)/sensitivity.
struct CurrentSensorParams {
  int adc_bits = 8;
  double vref_v = 5.0;
  double offset_v = 2.5;
  double sensitivity_v_per_a = 0.037;
  double noise_counts_sd = 0.0;  // optional Gaussian noise on the count (0: none)
};

// Estimate of the servo's internal position loop, used only when a replay has commands
// and joint angles but no duty: d = clamp(gain*(target - angle), -1, 1).
struct PositionLoopParams {
  double gain_per_rad = 12.0;  // as the Simbody model (data/amos2.json): full duty at ~5 deg
};

// Every parameter of the electrical side of the robot.
struct ElectricalParams {
  double supply_voltage_v = 5.0;
  ServoDatasheet servo;
  double quiescent_current_a = 0.0764;  // per servo board; FITTED to epsilon = 23.6 (amos calibrate-energy, integrator revision 2)
  double bj_extra_gear_ratio = 3.0;
  double bj_extra_gear_efficiency = 1.0;
  RegenPolicy regen = RegenPolicy::Dissipate;
  CurrentSensorParams sensor;
  PositionLoopParams position_loop;
  std::string origin = "built-in defaults";  // file the values came from

  ServoConstants legServo() const;       // TC, CTr, FTi
  ServoConstants backboneServo() const;  // BJ
  ServoConstants servoFor(int motor) const { return motor == 18 ? backboneServo() : legServo(); }
};

// servo_electrical.json in amos::dataDir() ($AMOS_DATA_DIR, the installed share/amos, or
// the source tree's data/).
std::string defaultParameterFile();

// Reads a parameter file. Throws std::runtime_error whose message names the file and the
// offending field ("<file>: field 'servo.stall_current_a.value': ...").
ElectricalParams loadElectricalParams(const std::string& path);
ElectricalParams parseElectricalParams(const nlohmann::json& j, const std::string& origin);

// One servo's electrical equations (stateless; the state lives in ServoBus).
class ServoElectricalModel {
 public:
  ServoElectricalModel() = default;
  ServoElectricalModel(const ServoConstants& c, double quiescent_current_a)
      : c_(c), iq_(quiescent_current_a) {}

  const ServoConstants& constants() const { return c_; }
  double quiescentCurrent() const { return iq_; }

  static double clampDuty(double d) { return d > 1 ? 1 : (d < -1 ? -1 : d); }
  double appliedVoltage(double duty) const { return clampDuty(duty) * c_.supply_voltage_v; }
  double backEmf(double omega) const { return c_.emf_constant_joint * omega; }
  double motorSpeed(double omega) const { return c_.gear_ratio * omega; }  // [rad/s]
  // di/dt of the averaged armature circuit.
  double currentRate(double i, double duty, double omega) const {
    return (appliedVoltage(duty) - c_.resistance_ohm * i - backEmf(omega)) / c_.inductance_h;
  }
  double steadyCurrent(double duty, double omega) const {
    return (appliedVoltage(duty) - backEmf(omega)) / c_.resistance_ohm;
  }
  // PWM-averaged current the bridge takes from the bus (signed; < 0 = regeneration).
  double bridgeCurrent(double duty, double i) const { return clampDuty(duty) * i; }
  // Steady-state supply current of this servo alone (quiescent included), regeneration
  // per Dissipate (clamped) or Recover (signed); SharedBus acts on the sum, so a single
  // servo is treated as Dissipate here.
  double steadySupplyCurrent(double duty, double omega,
                             RegenPolicy p = RegenPolicy::Dissipate) const;

  // The Simbody servo's torque-speed line and its inverse (duty from torque and speed).
  double lineTorque(double duty, double omega) const {
    return c_.stall_torque_nm * (clampDuty(duty) - omega / c_.no_load_speed_rad_s);
  }
  double dutyFromTorque(double torque, double omega) const {
    return clampDuty(torque / c_.stall_torque_nm + omega / c_.no_load_speed_rad_s);
  }
  // Joint torque produced by motor current i at joint speed omega (quasi-static):
  // shaft torque K*(i - i0*sgn(i)); the gearbox passes it with eta when the motor drives
  // the load and with 1/eta when the load drives the motor.
  double jointTorqueFromCurrent(double i, double omega) const;

 private:
  ServoConstants c_{};
  double iq_ = 0;
};

}  // namespace amos::energetics
