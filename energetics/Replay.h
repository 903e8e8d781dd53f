// Offline replay: predicted servo current over a recorded trajectory, e.g. to check a
// real robot's current log against the model.
//
// Sample k of a trajectory holds the inputs of the period [t_k, t_{k+1}) (the last period
// lasts last_period_s, or as long as the one before). Inputs, in order of preference:
//   DutyOmega        duty and joint speed (what the Simbody model reports)
//   TorqueOmega      torque and joint speed; duty from the inverted torque-speed line
//   CommandPosition  commands in [-1, 1] and joint angles sampled at t_k; the period's
//                    speed is (q_{k+1} - q_k)/dt (the exact period mean), the duty an
//                    estimate of the servo's position loop at the period's mid angle.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "energetics/EnergyAccumulator.h"
#include "energetics/ServoBus.h"

namespace amos::energetics {

using MotorRow = std::array<double, kMotors>;

struct RecordedTrajectory {
  std::vector<double> time_s;             // strictly increasing
  std::vector<MotorRow> duty;             // each: empty or one row per sample
  std::vector<MotorRow> torque_nm;
  std::vector<MotorRow> omega_rad_s;
  std::vector<MotorRow> command;
  std::vector<MotorRow> joint_rad;
  std::vector<double> measured_current_a;  // optional log to compare with
  long partial_bytes = 0;                  // a cut last line (no newline) skipped: its bytes
};

enum class ReplaySource { Auto, DutyOmega, TorqueOmega, CommandPosition };
const char* replaySourceName(ReplaySource s);

struct JointRange {
  double lo_rad = 0, hi_rad = 0;  // command -1 -> lo, +1 -> hi
};
// The Simbody model's joint ranges and sign convention (data/amos2.json "joints"): TC
// front/hind +-70 deg, middle +-60, CTr +-75, FTi -130..-20 (0 = tibia in line with the
// femur, extension +), BJ +-45. Pass others if the joint angles use another convention.
std::array<JointRange, kMotors> defaultJointRanges();

struct ReplayOptions {
  ReplaySource source = ReplaySource::Auto;  // Auto: the first complete one in the order above
  std::array<JointRange, kMotors> ranges = defaultJointRanges();
  double last_period_s = 0;  // 0: same as the previous period
  IntegratorOptions integrator;
};

struct ReplayResult {
  ReplaySource source_used = ReplaySource::Auto;
  std::vector<StepRecord> steps;
  EnergyAccumulator energy;  // over all steps (model current and simulated sensor)
  // Only if measured_current_a was given:
  double measured_mean_a = 0, predicted_mean_a = 0, rms_error_a = 0;
};

// Throws std::runtime_error on missing/inconsistent columns or non-increasing times.
ReplayResult replay(const ElectricalParams& p, const RecordedTrajectory& traj,
                    const ReplayOptions& opts = {});

// Reads a CSV trajectory with a header row: "t_s", and for any of the inputs one column
// per motor named <prefix><motor name> with prefix duty_, torque_, omega_, cmd_, q_
// (e.g. duty_TR0 ... duty_BJ), plus optionally "current_a" or "current_adc" (raw counts,
// decoded with the sensor model of p). A last line without its newline is skipped
// (partial_bytes). Throws std::runtime_error naming file and line; a file over
// kLineFileLimit (common/ReadFile.h) is "too large".
RecordedTrajectory readTrajectoryCsv(const std::string& path, const ElectricalParams& p);

}  // namespace amos::energetics
