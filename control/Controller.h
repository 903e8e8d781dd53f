// Top level of the neural control architecture: sensor preprocessing, NLC (CPG, PCPG,
// PSN, VRNs, motor neurons, delay lines, motor mapping), LRC (searching and elevator
// reflexes), BJC (ICO learning circuit + backbone network) and obstacle avoidance.
//
// The step is a pure function of (config, state, sensors): ControllerState is a plain
// copyable struct holding everything that evolves, so a copy is a checkpoint and
// assigning it back restores the run exactly.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "control/Bjc.h"
#include "control/Cpg.h"
#include "control/CpgPostprocessing.h"
#include "control/IcoLearning.h"
#include "control/MotorDelays.h"
#include "control/MotorNeurons.h"
#include "control/ObstacleAvoidance.h"
#include "control/Preprocessing.h"
#include "control/Psn.h"
#include "control/SearchingReflex.h"
#include "control/Sensors.h"
#include "control/Vrn.h"
#include "robot/RobotIO.h"

namespace amos::control {

// How a trial or a learning episode starts and what ends it (issue 29).
// Fresh: every trial is a new controller, whose start-up gates are closed (BJC for
// bjc_start_steps, the searching reflex for reflex_start_steps); the reflex is x0 > 0.9 on
// either side; a learning reset puts back only the mechanics (amos up to issue 29).
// Original: as the original harness (gorobots_edu archive/dennis/amosii/
// adaptive_climbing_control_ii/sim/main.cpp), which runs all trials and episodes of a sweep
// on one controller: every trial but the very first starts where the last one left the
// controller, its gates open and its CPG anywhere in its cycle (makeState runs the controller
// on the ground for the gates' steps + start_phase_steps, then clears its learning signals);
// the reflex ends a trial once both sides have latched x0 > 0.9 (ir_reflex_reset > 0.98 on
// both US sides); and putting the robot back clears the learning signals (resetSignals()).
enum class Harness { Fresh, Original };
Harness harnessByName(const std::string& name);  // "fresh" | "original"; std::invalid_argument
const char* harnessName(Harness h);

struct ControllerConfig {
  double c = 0.03;                         // CPG parameter, (0, 0.19]; see gaitByName()
  double control_period_s = 1.0 / 27.0;    // only converts times (convergence) to steps
  // Everything below that counts, counts control steps, as in the original.
  int tau_steps = 16;                      // ipsilateral delay between legs
  int tau_l_steps = 48;                    // delay between the sides
  int bjc_start_steps = 50;                // BJC runs from step index > this
  int reflex_start_steps = 500;            // forward models run from step index > this
  bool searching_reflex = true;
  bool elevator_reflex = true;
  bool pure_foot_signal = true;            // searching error = fs + 1 (the original's choice)
  double heading_gain = 4.0;               // steer = -1 +- gain*BY_ori (heading hold)
  // BJC
  bool bjc_enabled = true;                 // off: BJ command held at its normal 0
  BjcVariant bjc_variant = BjcVariant::Paper;
  IcoParams ico;                           // mu, rho0, theta, omega (rho1 scale), learning
  double rho1_initial = 0.0;               // both sides, applied by makeState()/reset()
  int us_delay_steps = 100;                // learner output -> BJC delay
  double convergence_time_s = 900.0;       // rho1 unchanged this long -> converged
  Harness harness = Harness::Fresh;        // start-up and reflex semantics (above)
  int start_phase_steps = 0;               // Original: where in the CPG cycle a trial starts
                                           // (startPhaseSteps draws it from the trial's seed)
  AvoidanceParams avoidance;

  // The original code's settings (reproduces the reference vectors): code BJC network,
  // learning off, rho1 = 0.
  static ControllerConfig original(double c = 0.03);
};

// Logged quantities of the last step. Index 0 = right US side, 1 = left.
struct ControllerOutputs {
  std::array<double, 2> x0{}, x1{}, rho1{}, learner{}, bjc_in{};
  double bj = 0.0;             // BJ command
  bool reflex = false;         // the robot ran into the obstacle (Harness says how that is seen)
  bool converged = false;      // rho1 unchanged for convergence_time_s
  bool avoidance_turn = false; // an avoidance turn was triggered in this step
};

struct ControllerState {
  long step = 0;  // number of completed steps (the original's global_count)
  // Preprocessing and learning
  FootPrepro feet;
  IrPrepro ir;
  std::array<IcoLearner, 2> ico;   // right (FR_us), left (FL_us)
  long steps_since_rho1_change = 0;
  // NLC
  double switch_out = 0.0;                  // PSN switch input neuron (input 1)
  std::array<double, 2> steer{-1.0, -1.0};  // VRN steer inputs: left, right
  std::array<double, 2> steer_out{};        // their input neurons' outputs
  Cpg cpg;
  CpgPostprocessing pcpg;
  Psn psn;
  Vrn vrn_left, vrn_right;
  MotorNeurons mn;
  MotorDelays delays;
  std::array<double, kMotors> pre{};        // after delay lines, before mapping; [18] = BJC
  std::array<double, kLegs> delta_tc{};
  // LRC
  std::array<SearchingReflex, kLegs> search;
  std::array<double, kLegs> acc_error{};
  std::array<double, kLegs> tc_error{};
  // BJC
  Bjc bjc;
  std::array<double, 4> bjc_net_in{};       // inputs set on BJC neurons 0..3 (logging)
  ObstacleAvoidance avoid;
  MotorFrame cmd;
  ControllerOutputs out;
};

// Fresh state for a configuration (buffer sizes and rho1_initial come from it); with the
// original harness, the state after its pre-roll (Harness above).
ControllerState makeState(const ControllerConfig& cfg);

// A start phase for the original harness, in [0, the CPG's period at c) control steps,
// drawn from a trial's seed (deterministic; decorrelated from the seed's other uses).
int startPhaseSteps(double c, std::uint64_t seed);
// Sets cfg.start_phase_steps from the seed under the original harness (else leaves it).
void drawStartPhase(ControllerConfig& cfg, std::uint64_t seed);

// One control step from sensors in the original's conventions.
MotorFrame stepOriginal(const ControllerConfig& cfg, ControllerState& s,
                        const OriginalSensors& in);
// One control step from a SensorFrame (converted by fromSensorFrame()).
MotorFrame step(const ControllerConfig& cfg, ControllerState& s, const SensorFrame& in);

class Controller {
 public:
  explicit Controller(const ControllerConfig& cfg = {});
  MotorFrame step(const SensorFrame& in) { return control::step(cfg_, s_, in); }
  MotorFrame stepOriginal(const OriginalSensors& in) { return control::stepOriginal(cfg_, s_, in); }
  void reset() { s_ = makeState(cfg_); }
  const ControllerState& state() const { return s_; }
  void setState(const ControllerState& s) { s_ = s; }
  const ControllerConfig& config() const { return cfg_; }
  // Changes switches mid-run (e.g. learning off, omega); buffer sizes must not change.
  void setConfig(const ControllerConfig& cfg);
  const ControllerOutputs& outputs() const { return s_.out; }
  void setRho1(double right, double left);
  // The original harness's resetSignals() for both US sides (IcoLearner::clearSignals()).
  void resetSignals();
  // Clears only the reflex latches (autonomous learning, which turns away instead of a reset).
  void clearReflexLatches();

 private:
  ControllerConfig cfg_;
  ControllerState s_;
};

}  // namespace amos::control
