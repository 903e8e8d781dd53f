#include "sim/TimeSeries.h"

#include <iomanip>

namespace amos::sim {

TimeSeries::TimeSeries(const std::string& path, const model::SimRobot& robot, const TrialController& controller,
                       std::vector<const TrialObserver*> others)
    : file_(path), sim_(robot), controller_(controller), others_(std::move(others)) {
  std::ostream& out = file_.out();
  out << std::setprecision(9);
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
  for (const auto& n : controller.logNames()) out << ',' << n;
  for (const TrialObserver* o : others_)
    for (const auto& n : o->logNames()) out << ',' << n;
  out << '\n';
}

// One row per period: the sensors the controller read, its commands, and what the robot
// and the observers report for the period those commands drove.
void TimeSeries::afterPeriod(const RobotIO& robot, const SensorFrame& s, const MotorFrame& m) {
  std::ostream& out = file_.out();
  out << s.time_s;
  for (const auto& p : sim_.bodyPoses())
    out << ',' << p.x << ',' << p.y << ',' << p.z << ',' << p.qw << ',' << p.qx << ',' << p.qy << ',' << p.qz;
  for (double v : m.cmd) out << ',' << v;
  for (double v : s.joint) out << ',' << v;
  for (double v : robot.servoSample().torque_nm) out << ',' << v;
  for (double v : s.us) out << ',' << v;
  for (double v : s.fc) out << ',' << v;
  for (double v : s.ir) out << ',' << v;
  out << ',' << s.roll << ',' << s.pitch << ',' << s.yaw;
  for (double v : controller_.logValues()) out << ',' << v;
  for (const TrialObserver* o : others_)
    for (double v : o->logValues()) out << ',' << v;
  out << '\n';
}

}  // namespace amos::sim
