#include "control/Controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/SplitMix.h"
#include "control/CpgRhythm.h"
#include "control/ElevatorReflex.h"
#include "control/MotorMapping.h"

namespace amos::control {

ControllerConfig ControllerConfig::original(double c) {
  ControllerConfig cfg;
  cfg.c = c;
  cfg.bjc_variant = BjcVariant::OriginalCode;
  cfg.ico.learning = false;
  cfg.rho1_initial = 0.0;
  return cfg;
}

Harness harnessByName(const std::string& name) {
  if (name == "fresh") return Harness::Fresh;
  if (name == "original") return Harness::Original;
  throw std::invalid_argument("harness must be fresh or original, got '" + name + "'");
}

const char* harnessName(Harness h) { return h == Harness::Original ? "original" : "fresh"; }

namespace {

void checkConfig(const ControllerConfig& cfg) {
  validateC(cfg.c);
  if (!(cfg.control_period_s > 0.0))
    throw std::invalid_argument("control_period_s = " + std::to_string(cfg.control_period_s) +
                                " must be > 0");
  if (cfg.tau_steps < 1 || cfg.tau_l_steps < 1 || cfg.us_delay_steps < 0)
    throw std::invalid_argument("delays (tau_steps, tau_l_steps, us_delay_steps) must be >= 1");
  checkAvoidance(cfg.avoidance);
}

void checkMatches(const ControllerConfig& cfg, const ControllerState& s) {
  if (s.delays.tau != cfg.tau_steps || s.delays.tau_l != cfg.tau_l_steps ||
      static_cast<int>(s.ico[0].delay.buffer.size()) != 2 * cfg.us_delay_steps + 1)
    throw std::invalid_argument("ControllerState does not match the configured delays; "
                                "create it with makeState(config)");
}

double clamp1(double v) { return v > 1.0 ? 1.0 : (v < -1.0 ? -1.0 : v); }

// The original harness's trials after its first begin with the controller as the last trial
// left it: past its start-up gates, the CPG anywhere in its cycle. Stood in for by running
// it with the feet on flat ground and nothing ahead for the gates' steps + the start phase,
// then clearing its learning signals as the original does between trials.
void preRoll(const ControllerConfig& cfg, ControllerState& s) {
  OriginalSensors ground;
  ground.fs.fill(1.0);
  // The pre-roll starts gated (s.step from 0), as the original's first trial; Fresh only
  // keeps its reflex the either-side one (nothing is ahead: it never fires).
  ControllerConfig quiet = cfg;
  quiet.harness = Harness::Fresh;
  const int steps = std::max(cfg.bjc_start_steps, cfg.reflex_start_steps) + 1 + std::max(0, cfg.start_phase_steps);
  for (int k = 0; k < steps; ++k) stepOriginal(quiet, s, ground);
  for (IcoLearner& l : s.ico) l.clearSignals();
  s.steps_since_rho1_change = 0;
  s.out = ControllerOutputs{};
}

}  // namespace

ControllerState makeState(const ControllerConfig& cfg) {
  checkConfig(cfg);
  ControllerState s;
  s.delays = MotorDelays(cfg.tau_steps, cfg.tau_l_steps);
  for (auto& l : s.ico) {
    l = IcoLearner(cfg.us_delay_steps);
    l.rho1 = cfg.rho1_initial;
  }
  for (int leg = 0; leg < kLegs; ++leg) s.search[leg] = SearchingReflex(kForwardModelWeights[leg]);
  s.bjc = Bjc(cfg.bjc_variant);
  if (cfg.harness == Harness::Original) preRoll(cfg, s);
  return s;
}

void drawStartPhase(ControllerConfig& cfg, std::uint64_t seed) {
  if (cfg.harness == Harness::Original) cfg.start_phase_steps = startPhaseSteps(cfg.c, seed);
}

int startPhaseSteps(double c, std::uint64_t seed) {
  const double period = measureCpgRhythm(c, 300, 2).period_steps;
  const std::uint64_t z = splitmix64(seed);
  return static_cast<int>(z % static_cast<std::uint64_t>(std::max(1.0, std::ceil(period))));
}

MotorFrame stepOriginal(const ControllerConfig& cfg, ControllerState& s,
                        const OriginalSensors& in) {
  checkConfig(cfg);
  checkMatches(cfg, s);
  if (s.bjc.variant != cfg.bjc_variant) s.bjc = Bjc(cfg.bjc_variant);

  // 1) Preprocessing and ICO learning.
  s.feet.step(in.fs);
  s.ir.step(in.ir);
  const auto& fs = s.feet.out;
  bool rhoChanged = false;
  for (int k = 0; k < 2; ++k) {
    const double before = s.ico[k].rho1;
    s.ico[k].step(in.us[k], cfg.ico, cfg.us_delay_steps);
    rhoChanged = rhoChanged || s.ico[k].rho1 != before;
  }
  s.steps_since_rho1_change = rhoChanged ? 0 : s.steps_since_rho1_change + 1;

  // 2) NLC. All neurons update synchronously from the previous step's outputs, so each
  // layer (CPG -> PCPG -> PSN -> VRN -> motor neurons) adds one step of delay.
  const std::array<double, 2> cpgPrev{s.cpg.net.out(0), s.cpg.net.out(1)};
  const double pcpg0 = s.pcpg.ch[0].out, pcpg1 = s.pcpg.ch[1].out;
  const double psn10 = s.psn.n10(), psn11 = s.psn.n11();
  const double vrnL = s.vrn_left.output(), vrnR = s.vrn_right.output();
  const double switchPrev = s.switch_out;
  const std::array<double, 2> steerPrev = s.steer_out;
  s.switch_out = 1.0;
  s.steer_out = s.steer;
  // Heading hold: the new steer inputs reach the VRNs only in the next steps.
  s.steer[0] = clamp1(-1.0 + cfg.heading_gain * in.by_ori);
  s.steer[1] = clamp1(-1.0 - cfg.heading_gain * in.by_ori);

  s.cpg.step(cfg.c);
  s.pcpg.step(cpgPrev);
  s.psn.step(switchPrev, pcpg0, pcpg1);
  s.vrn_left.step(psn11, steerPrev[0]);
  s.vrn_right.step(psn11, steerPrev[1]);
  s.mn.step(vrnL, vrnR, psn10, psn11);

  // 3) BJC (gated during start-up, as in the original).
  if (!cfg.bjc_enabled) {
    s.pre[18] = 0.0;
  } else if (s.step > cfg.bjc_start_steps) {
    BjcInputs b;
    b.up = 0.5 * (s.ico[0].bjc_in + s.ico[1].bjc_in);
    b.front_fs = 0.5 * (fs[R0] + fs[L0]);
    b.middle_fs = 0.5 * (fs[R1] + fs[L1]);
    const double o5 = s.bjc.net.out(5);
    s.bjc_net_in = {b.up, b.front_fs, o5 < 0.0 ? o5 : 0.0, o5 > 0.0 ? o5 : 0.0};
    s.pre[18] = s.bjc.step(b);
  }

  // 4) Delay lines derive all legs from the hind legs' motor neurons.
  std::array<double, kMotors> mn{};
  for (int m = 0; m < kMotors; ++m) mn[m] = s.mn.out(m);
  s.delays.step(mn, s.steer[0], s.steer[1], s.pre, s.delta_tc);

  // 5) LRC searching reflex: accumulated foot error while in stance.
  if (s.step > cfg.reflex_start_steps) {
    for (int leg = 0; leg < kLegs; ++leg)
      s.acc_error[leg] = s.search[leg].step(s.pre[motorIndex(JointKind::CTr, leg)], fs[leg],
                                            cfg.pure_foot_signal);
  }
  if (!cfg.searching_reflex) s.acc_error.fill(0.0);

  // 6) Motor mapping with the searching offset (halved for the front legs; TC none).
  auto& cmd = s.cmd.cmd;
  for (int m = 0; m < kMotors - 1; ++m) {
    const int leg = motorLeg(m);
    double search = motorKind(m) == JointKind::TC ? 0.0 : s.acc_error[leg];
    if (legPair(leg) == 0 && motorKind(m) != JointKind::TC) search = 0.5 * search;
    cmd[m] = walkingWindow(m, s.pre[m], search);
  }

  // 7) LRC elevator reflex (swing phase only).
  if (cfg.elevator_reflex) {
    ElevatorInputs e;
    e.ir = s.ir.out;
    e.fs = fs;
    for (int leg = 0; leg < kLegs; ++leg) e.error_neg[leg] = s.search[leg].error_neg;
    e.tc_error = s.tc_error;
    e.delta_tc = s.delta_tc;
    e.angle = in.angle;
    applyElevatorReflex(e, cmd);
  }
  cmd[18] = s.pre[18];
  s.tc_error = tcErrorFlags(cmd, fs);

  // 8) Obstacle avoidance and logging.
  ControllerOutputs& o = s.out;
  o.avoidance_turn = s.avoid.step(cfg.avoidance, s.ico[0].x0, s.ico[1].x0, in.by_ori);
  for (int k = 0; k < 2; ++k) {
    o.x0[k] = s.ico[k].x0;
    o.x1[k] = s.ico[k].x1;
    o.rho1[k] = s.ico[k].rho1;
    o.learner[k] = s.ico[k].learner;
    o.bjc_in[k] = s.ico[k].bjc_in;
  }
  o.bj = cmd[18];
  o.reflex = cfg.harness == Harness::Original ? s.ico[0].reflex_latch && s.ico[1].reflex_latch
                                              : o.x0[0] > 0.9 || o.x0[1] > 0.9;
  o.converged = static_cast<double>(s.steps_since_rho1_change) * cfg.control_period_s >=
                cfg.convergence_time_s;
  ++s.step;
  return s.cmd;
}

MotorFrame step(const ControllerConfig& cfg, ControllerState& s, const SensorFrame& in) {
  return stepOriginal(cfg, s, fromSensorFrame(in, s.avoid.heading_ref));
}

Controller::Controller(const ControllerConfig& cfg) : cfg_(cfg), s_(makeState(cfg)) {}

void Controller::setConfig(const ControllerConfig& cfg) {
  checkConfig(cfg);
  checkMatches(cfg, s_);
  cfg_ = cfg;
}

void Controller::resetSignals() {
  for (IcoLearner& l : s_.ico) l.clearSignals();
  s_.out.reflex = false;
}

void Controller::clearReflexLatches() {
  for (IcoLearner& l : s_.ico) l.reflex_latch = false;
  s_.out.reflex = false;
}

void Controller::setRho1(double right, double left) {
  s_.ico[0].rho1 = right;
  s_.ico[1].rho1 = left;
}

}  // namespace amos::control
