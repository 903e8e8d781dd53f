#include "energetics/Replay.h"
#include "common/SplitFields.h"
#include "common/PartialLine.h"
#include "common/ReadFile.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace amos::energetics {

const char* replaySourceName(ReplaySource s) {
  switch (s) {
    case ReplaySource::Auto: return "auto";
    case ReplaySource::DutyOmega: return "duty_omega";
    case ReplaySource::TorqueOmega: return "torque_omega";
    case ReplaySource::CommandPosition: return "command_position";
  }
  return "?";
}

std::array<JointRange, kMotors> defaultJointRanges() {
  constexpr double deg = 3.14159265358979323846 / 180.0;
  std::array<JointRange, kMotors> r{};
  for (int leg = 0; leg < kLegs; ++leg) {
    const double tc = legPair(leg) == 1 ? 60.0 : 70.0;
    r[motorIndex(JointKind::TC, leg)] = {-tc * deg, tc * deg};
    r[motorIndex(JointKind::CTr, leg)] = {-75.0 * deg, 75.0 * deg};
    r[motorIndex(JointKind::FTi, leg)] = {-130.0 * deg, -20.0 * deg};
  }
  r[18] = {-45.0 * deg, 45.0 * deg};
  return r;
}

namespace {

bool complete(const std::vector<MotorRow>& v, std::size_t n) { return !v.empty() && v.size() == n; }

void requireSize(const std::vector<MotorRow>& v, std::size_t n, const char* name) {
  if (!v.empty() && v.size() != n)
    throw std::runtime_error(std::string("replay: column '") + name + "' has " +
                             std::to_string(v.size()) + " rows, time has " + std::to_string(n));
}

}  // namespace

ReplayResult replay(const ElectricalParams& p, const RecordedTrajectory& tr,
                    const ReplayOptions& opts) {
  const std::size_t n = tr.time_s.size();
  if (n == 0) throw std::runtime_error("replay: empty trajectory");
  requireSize(tr.duty, n, "duty");
  requireSize(tr.torque_nm, n, "torque");
  requireSize(tr.omega_rad_s, n, "omega");
  requireSize(tr.command, n, "command");
  requireSize(tr.joint_rad, n, "joint");
  if (!tr.measured_current_a.empty() && tr.measured_current_a.size() != n)
    throw std::runtime_error("replay: measured_current_a must have one value per sample");
  for (std::size_t k = 0; k + 1 < n; ++k)
    if (!(tr.time_s[k + 1] > tr.time_s[k]))
      throw std::runtime_error("replay: time must increase strictly (sample " +
                               std::to_string(k + 1) + ")");
  if (n == 1 && !(opts.last_period_s > 0))
    throw std::runtime_error("replay: a single sample needs last_period_s > 0");

  ReplaySource src = opts.source;
  const bool has_omega = complete(tr.omega_rad_s, n);
  if (src == ReplaySource::Auto) {
    if (complete(tr.duty, n) && has_omega) src = ReplaySource::DutyOmega;
    else if (complete(tr.torque_nm, n) && has_omega) src = ReplaySource::TorqueOmega;
    else if (complete(tr.command, n) && complete(tr.joint_rad, n)) src = ReplaySource::CommandPosition;
    else
      throw std::runtime_error(
          "replay: need duty+omega, torque+omega or command+joint columns for every sample");
  }
  auto need = [&](const std::vector<MotorRow>& v, const char* name) {
    if (!complete(v, n))
      throw std::runtime_error(std::string("replay: source ") + replaySourceName(src) +
                               " needs column '" + name + "'");
  };
  switch (src) {
    case ReplaySource::DutyOmega: need(tr.duty, "duty"); need(tr.omega_rad_s, "omega"); break;
    case ReplaySource::TorqueOmega: need(tr.torque_nm, "torque"); need(tr.omega_rad_s, "omega"); break;
    case ReplaySource::CommandPosition: need(tr.command, "command"); need(tr.joint_rad, "joint"); break;
    case ReplaySource::Auto: break;
  }

  auto period = [&](std::size_t k) {
    if (k + 1 < n) return tr.time_s[k + 1] - tr.time_s[k];
    return opts.last_period_s > 0 ? opts.last_period_s : tr.time_s[k] - tr.time_s[k - 1];
  };

  ServoBus bus(p, opts.integrator);
  bus.reset(tr.time_s[0]);
  ReplayResult res;
  res.source_used = src;
  res.energy = EnergyAccumulator(p.supply_voltage_v);
  res.steps.reserve(n);
  double se = 0, sum_meas = 0, sum_pred = 0, total_t = 0;

  for (std::size_t k = 0; k < n; ++k) {
    const double dt = period(k);
    PeriodInput in;
    switch (src) {
      case ReplaySource::DutyOmega:
        in.duty = tr.duty[k];
        in.omega_rad_s = tr.omega_rad_s[k];
        if (complete(tr.torque_nm, n)) {
          in.torque_nm = tr.torque_nm[k];
          in.has_torque = true;
        }
        break;
      case ReplaySource::TorqueOmega:
        in = periodInputFromTorque(p, tr.torque_nm[k], tr.omega_rad_s[k]);
        break;
      case ReplaySource::CommandPosition:
        for (int m = 0; m < kMotors; ++m) {
          const double q0 = tr.joint_rad[k][m];
          // Forward difference = exact mean speed of the period; the last one backward.
          const double w = k + 1 < n ? (tr.joint_rad[k + 1][m] - q0) / dt
                                     : (q0 - tr.joint_rad[k - 1][m]) / period(k - 1);
          const JointRange& rg = opts.ranges[m];
          const double c = ServoElectricalModel::clampDuty(tr.command[k][m]);
          const double target = rg.lo_rad + 0.5 * (c + 1.0) * (rg.hi_rad - rg.lo_rad);
          const double q_mid = q0 + 0.5 * w * dt;
          in.omega_rad_s[m] = w;
          in.duty[m] = ServoElectricalModel::clampDuty(p.position_loop.gain_per_rad * (target - q_mid));
        }
        break;
      case ReplaySource::Auto: break;
    }
    StepRecord r = bus.step(in, dt);
    res.energy.add(r);
    if (!tr.measured_current_a.empty()) {
      const double e = r.bus_current_a - tr.measured_current_a[k];
      se += e * e * dt;
      sum_meas += tr.measured_current_a[k] * dt;
      sum_pred += r.bus_current_a * dt;
      total_t += dt;
    }
    res.steps.push_back(r);
  }
  if (total_t > 0) {
    res.measured_mean_a = sum_meas / total_t;
    res.predicted_mean_a = sum_pred / total_t;
    res.rms_error_a = std::sqrt(se / total_t);
  }
  return res;
}

// ---------------------------------------------------------------------------------------

namespace {

// splitFields, each cell trimmed of blanks (hand-edited trajectories).
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out = splitFields(line);
  for (std::string& cell : out) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    cell = b == std::string::npos ? std::string() : cell.substr(b, e - b + 1);
  }
  return out;
}

}  // namespace

RecordedTrajectory readTrajectoryCsv(const std::string& path, const ElectricalParams& p) {
  std::string text = readFileLimited(path, kLineFileLimit);
  const long partial = dropPartialLastLine(text);  // reported in partial_bytes
  std::istringstream in(std::move(text));
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty file");
  const std::vector<std::string> header = splitCsv(line);
  std::map<std::string, int> col;
  for (int c = 0; c < static_cast<int>(header.size()); ++c) {
    if (col.count(header[c]))
      throw std::runtime_error(path + ": line 1: duplicate column '" + header[c] + "'");
    col[header[c]] = c;
  }
  if (!col.count("t_s")) throw std::runtime_error(path + ": line 1: no column 't_s'");

  struct Group {
    const char* prefix;
    std::vector<MotorRow>* dest;
    std::array<int, kMotors> cols{};
    bool present = false;
  };
  RecordedTrajectory tr;
  tr.partial_bytes = partial;
  Group groups[] = {{"duty_", &tr.duty, {}, false},      {"torque_", &tr.torque_nm, {}, false},
                    {"omega_", &tr.omega_rad_s, {}, false}, {"cmd_", &tr.command, {}, false},
                    {"q_", &tr.joint_rad, {}, false}};
  for (Group& g : groups) {
    int found = 0;
    for (int m = 0; m < kMotors; ++m) {
      auto it = col.find(g.prefix + motorName(m));
      g.cols[m] = it == col.end() ? -1 : it->second;
      found += it != col.end();
    }
    if (found != 0 && found != kMotors)
      throw std::runtime_error(path + ": line 1: columns '" + g.prefix +
                               "*' must cover all 19 motors (found " + std::to_string(found) + ")");
    g.present = found == kMotors;
  }
  const int c_amp = col.count("current_a") ? col["current_a"] : -1;
  const int c_adc = col.count("current_adc") ? col["current_adc"] : -1;
  if (c_amp >= 0 && c_adc >= 0)
    throw std::runtime_error(path + ": line 1: give either current_a or current_adc, not both");
  const CurrentSensor sensor(p.sensor);

  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> cells = splitCsv(line);
    auto cell = [&](int c) {
      if (c >= static_cast<int>(cells.size()))
        throw std::runtime_error(path + ": line " + std::to_string(lineno) + ": too few cells");
      try {
        std::size_t used = 0;
        const double v = std::stod(cells[c], &used);
        if (used != cells[c].size()) throw std::invalid_argument("trailing");
        return v;
      } catch (const std::exception&) {
        throw std::runtime_error(path + ": line " + std::to_string(lineno) + ": column '" +
                                 header[c] + "': not a number: '" + cells[c] + "'");
      }
    };
    tr.time_s.push_back(cell(col["t_s"]));
    for (Group& g : groups) {
      if (!g.present) continue;
      MotorRow row{};
      for (int m = 0; m < kMotors; ++m) row[m] = cell(g.cols[m]);
      g.dest->push_back(row);
    }
    if (c_amp >= 0) tr.measured_current_a.push_back(cell(c_amp));
    if (c_adc >= 0) tr.measured_current_a.push_back(sensor.decode(static_cast<int>(std::lround(cell(c_adc)))));
  }
  if (tr.time_s.empty()) throw std::runtime_error(path + ": no data rows");
  return tr;
}

}  // namespace amos::energetics
