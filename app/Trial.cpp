#include "app/Trial.h"

#include <cmath>
#include <iomanip>
#include <optional>

#include "app/AtomicFile.h"

namespace amos::app {
namespace {

constexpr double kRad2Deg = 180.0 / M_PI;

void writeHeader(std::ostream& out, const model::SimRobot& robot, const TrialController& c, const TrialSpec& spec) {
  out << "time_s";
  for (const auto& n : robot.bodyNames())
    for (const char* k : {"x", "y", "z", "qw", "qx", "qy", "qz"}) out << ',' << n << '_' << k;
  for (int m = 0; m < kMotors; ++m) out << ",cmd_" << motorName(m);
  for (int m = 0; m < kMotors; ++m) out << ",angle_" << motorName(m) << "_rad";
  for (int m = 0; m < kMotors; ++m) out << ",torque_" << motorName(m) << "_nm";
  out << ",us_right,us_left";
  for (int l = 0; l < kLegs; ++l) out << ",fc_" << legName(l);
  for (int l = 0; l < kLegs; ++l) out << ",ir_" << legName(l);
  out << ",roll_rad,pitch_rad,yaw_rad";
  for (const auto& n : c.logNames()) out << ',' << n;
  for (const TrialObserver* o : spec.observers)
    for (const auto& n : o->logNames()) out << ',' << n;
  out << '\n';
}

void writeRow(std::ostream& out, const model::SimRobot& robot, const SensorFrame& s, const MotorFrame& m,
              const TrialController& c, const TrialSpec& spec) {
  out << s.time_s;
  for (const auto& p : robot.bodyPoses())
    out << ',' << p.x << ',' << p.y << ',' << p.z << ',' << p.qw << ',' << p.qx << ',' << p.qy << ',' << p.qz;
  for (double v : m.cmd) out << ',' << v;
  for (double v : s.joint) out << ',' << v;
  for (double v : robot.servoSample().torque_nm) out << ',' << v;
  for (double v : s.us) out << ',' << v;
  for (double v : s.fc) out << ',' << v;
  for (double v : s.ir) out << ',' << v;
  out << ',' << s.roll << ',' << s.pitch << ',' << s.yaw;
  for (double v : c.logValues()) out << ',' << v;
  for (const TrialObserver* o : spec.observers)
    for (double v : o->logValues()) out << ',' << v;
  out << '\n';
}

}  // namespace

TrialResult runTrial(model::SimRobot& robot, TrialController& controller, const TrialSpec& spec) {
  std::optional<PartFile> ts;
  if (!spec.timeseries_path.empty()) {
    ts.emplace(spec.timeseries_path);
    ts->out() << std::setprecision(9);
    writeHeader(ts->out(), robot, controller, spec);
  }
  for (TrialObserver* o : spec.observers) o->start(robot);
  const TrunkPose start = robot.trunkPose();
  TrialResult r;
  // The rear segment's reference point is the trunk's middle at the normal BJ angle.
  const double half_trunk = robot.description().trunk.length / 2;
  const bool has_obstacle = robot.terrain().spec != "none" && !robot.terrain().spec.empty();
  const double face = robot.terrain().faceX;
  bool reached = false, climbed = false;
  auto finish = [&](const char* outcome, std::string reason) {
    r.outcome = outcome;
    r.reason = std::move(reason);
  };
  try {
    while (true) {
      const SensorFrame s = robot.sense();
      const MotorFrame m = controller.step(s);
      robot.command(m);
      robot.advance();
      for (TrialObserver* o : spec.observers) o->afterPeriod(robot, s, m);
      // One row per period: the sensors the controller read, its commands, and what the
      // robot and the observers report for the period those commands drove.
      if (ts) writeRow(ts->out(), robot, s, m, controller, spec);
      ++r.steps;
      const TrunkPose p = robot.trunkPose();
      r.time_s = robot.time();
      r.distance_m = p.x - start.x;
      r.lateral_m = p.y - start.y;
      r.max_pitch_deg = std::max(r.max_pitch_deg, std::abs(p.pitch) * kRad2Deg);
      r.max_roll_deg = std::max(r.max_roll_deg, std::abs(p.roll) * kRad2Deg);
      reached = reached || p.x + half_trunk >= face - kReachedMargin;
      climbed = climbed || p.x - half_trunk > face;
      if (std::abs(p.roll) * kRad2Deg > spec.fall_angle_deg || std::abs(p.pitch) * kRad2Deg > spec.fall_angle_deg) {
        finish("fell", "trunk tilted beyond " + std::to_string(spec.fall_angle_deg) + " degrees");
        break;
      }
      if (controller.reflex()) {
        finish("reflex", "the reflex fired: the robot ran into the obstacle");
        break;
      }
      if (std::abs(r.lateral_m) > spec.lane_half_width_m) {
        finish("left-lane", "trunk left the lane sideways");
        break;
      }
      if (spec.distance_m > 0 && r.distance_m >= spec.distance_m) {
        finish("success", "advanced the goal distance");
        break;
      }
      if (r.time_s >= spec.time_limit_s - 1e-9) {
        if (spec.distance_m > 0) finish("timeout", "time limit reached before the goal");
        else finish("ended", "time limit reached");
        break;
      }
    }
  } catch (const model::Diverged& e) {
    r.time_s = robot.time();
    finish("diverged", e.what());
  }
  if (has_obstacle)
    r.at_obstacle = climbed ? "climbed" : r.outcome == "reflex" ? "reflex" : reached ? "stuck" : "not-reached";
  if (ts) ts->commit();
  return r;
}

nlohmann::json trialResultJson(const TrialResult& r) {
  return {{"outcome", r.outcome},
          {"reason", r.reason},
          {"at_obstacle", r.at_obstacle},
          {"time_s", r.time_s},
          {"distance_m", r.distance_m},
          {"lateral_m", r.lateral_m},
          {"speed_m_s", r.time_s > 0 ? r.distance_m / r.time_s : 0.0},
          {"max_pitch_deg", r.max_pitch_deg},
          {"max_roll_deg", r.max_roll_deg},
          {"control_steps", r.steps}};
}

}  // namespace amos::app
