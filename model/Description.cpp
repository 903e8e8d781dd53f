#include "model/Description.h"
#include "model/Bounds.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "common/DataDir.h"
#include "model/JsonFields.h"
#include "robot/RobotIO.h"


namespace amos::model {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Physical ranges (issue 33, class 14): wide enough for any legged robot of this kind (the
// divergence tests' 1e9 N/m contact and 1e4 N m servos among them), narrow enough that a
// 1e-300 kg trunk or a 1e308 m sensor range is refused instead of simulated.
constexpr double kMinLength = 1e-4, kMaxLength = 10;     // m
constexpr double kMinMass = 1e-4, kMaxMass = 1000;        // kg

double length(const JsonFields& f, const std::string& p) { return f.inRange(p, kMinLength, kMaxLength); }
double mass(const JsonFields& f, const std::string& p) { return f.inRange(p, kMinMass, kMaxMass); }

Segment segment(const JsonFields& f, const std::string& p) {
  return {length(f, p + ".length"), length(f, p + ".radius"), mass(f, p + ".mass")};
}

std::array<double, 2> rangeDeg(const JsonFields& f, const std::string& p, double lo, double hi) {
  const auto& v = f.at(p);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    f.fail(p, "expected [min, max] in degrees");
  const double a = v[0].get<double>(), b = v[1].get<double>();
  if (!(a < b)) f.fail(p, "min must be below max");
  if (a < lo || b > hi) f.fail(p, "outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "] degrees");
  return {a * kDeg, b * kDeg};
}

}  // namespace

std::string dataDir() { return amos::dataDir(); }
std::string defaultDescriptionPath() { return dataDir() + "/amos2.json"; }

double Description::legMass() const {
  return legs.shoulder.mass + legs.coxa.mass + legs.femur.mass + legs.tibia.mass + legs.foot_mass;
}
double Description::totalMass() const { return trunk.mass + kLegs * legMass(); }

std::array<double, 2> Description::range(int motor) const {
  switch (motorKind(motor)) {
    case JointKind::TC: return joints.tc[legPair(motorLeg(motor))];
    case JointKind::CTr: return joints.ctr;
    case JointKind::FTi: return joints.fti;
    case JointKind::BJ: return joints.bj;
  }
  return joints.bj;
}

double Description::commandToAngle(int motor, double cmd) const {
  const auto r = range(motor);
  return r[0] + (std::clamp(cmd, -1.0, 1.0) + 1.0) / 2.0 * (r[1] - r[0]);
}

double Description::angleToCommand(int motor, double angle) const {
  const auto r = range(motor);
  return 2.0 * (angle - r[0]) / (r[1] - r[0]) - 1.0;
}

Description loadDescription(const std::string& path) {
  const nlohmann::json doc = parseJsonFile(path);
  const JsonFields f(doc, path);
  Description d;
  d.source = path;
  d.name = f.string("name");

  d.trunk = {length(f, "trunk.length"), length(f, "trunk.width"), length(f, "trunk.height"),
             length(f, "trunk.front_length"), mass(f, "trunk.mass")};
  if (d.trunk.front_length >= d.trunk.length) f.fail("trunk.front_length", "must be shorter than trunk.length");

  const char* pairs[3] = {"front", "middle", "hind"};
  for (int i = 0; i < 3; ++i) {
    const std::string p = std::string("legs.mount_x.") + pairs[i];
    d.legs.mount_x[i] = f.inRange(p, -d.trunk.length / 2, d.trunk.length / 2);
  }
  const double bjX = d.trunk.length / 2 - d.trunk.front_length;
  if (d.legs.mount_x[0] <= bjX) f.fail("legs.mount_x.front", "front legs must sit on the front segment");
  if (d.legs.mount_x[1] >= bjX) f.fail("legs.mount_x.middle", "middle legs must sit on the rear segment");
  d.legs.mount_z = f.inRange("legs.mount_z", -d.trunk.height, d.trunk.height);
  d.legs.shoulder = segment(f, "legs.shoulder");
  d.legs.coxa = segment(f, "legs.coxa");
  d.legs.femur = segment(f, "legs.femur");
  d.legs.tibia = segment(f, "legs.tibia");
  d.legs.foot_radius = length(f, "legs.foot.radius");
  d.legs.foot_distance = length(f, "legs.foot.distance");
  d.legs.foot_mass = mass(f, "legs.foot.mass");

  for (int i = 0; i < 3; ++i)
    d.joints.tc[i] = rangeDeg(f, std::string("joints.TC.") + pairs[i], -120, 120);
  d.joints.ctr = rangeDeg(f, "joints.CTr", -120, 120);
  d.joints.fti = rangeDeg(f, "joints.FTi", -170, 170);
  d.joints.bj = rangeDeg(f, "joints.BJ", -90, 90);

  d.servo = {f.inRange("servo.stall_torque_nm", 1e-3, 1e5), f.inRange("servo.no_load_speed_rad_s", 1e-2, 1e3),
             f.inRange("servo.position_gain_per_rad", 1e-2, 1e7), f.inRange("servo.bj_gear_ratio", 0.1, 100),
             f.inRange("servo.stop_stiffness_nm_per_rad", 1e-2, 1e10), f.inRange("servo.stop_dissipation_s_per_m", 0, 1e4),
             f.inRange("servo.gear_ratio", 1, 5000), f.inRange("servo.rotor_inertia_kg_m2", 0, 1e-3)};

  d.sensors.us_range = length(f, "sensors.us.range");
  d.sensors.us_beam_half_angle_deg = f.inRange("sensors.us.beam_half_angle_deg", 0, 60);
  d.sensors.us_beam_rays = static_cast<int>(f.inRange("sensors.us.beam_rays", 1, 15));
  const auto& mounts = f.at("sensors.us.mounts");
  if (!mounts.is_array() || mounts.size() != 2) f.fail("sensors.us.mounts", "expected two mounts (right, left)");
  // A mount is the sensor its name says (us[0] right, us[1] left), whatever the order.
  bool seen[2] = {false, false};
  for (int i = 0; i < 2; ++i) {
    const std::string p = "sensors.us.mounts." + std::to_string(i);
    if (!mounts[i].is_object()) f.fail(p, "expected an object with name, position, yaw_deg, pitch_deg");
    const JsonFields m(mounts[i], f.file() + ": " + p);
    UsMount u;
    u.name = m.string("name");
    if (u.name != "right" && u.name != "left") f.fail(p + ".name", "must be \"right\" or \"left\", got \"" + u.name + "\"");
    const int side = u.name == "right" ? 0 : 1;
    if (seen[side]) f.fail(p + ".name", "\"" + u.name + "\" twice (one mount is \"right\", the other \"left\")");
    seen[side] = true;
    const auto& pos = m.at("position");
    if (!pos.is_array() || pos.size() != 3) f.fail(p + ".position", "expected [x, y, z]");
    for (int k = 0; k < 3; ++k) {
      if (!pos[k].is_number()) f.fail(p + ".position", "expected [x, y, z] numbers");
      u.position[k] = pos[k].get<double>();
      // in the front segment's frame: on or near the robot
      if (!(std::fabs(u.position[k]) <= 1)) f.fail(p + ".position", "each coordinate must be in [-1, 1] m");
    }
    u.yaw_deg = m.inRange("yaw_deg", -90, 90);
    u.pitch_deg = m.inRange("pitch_deg", -90, 90);
    d.sensors.us[side] = u;
  }
  d.sensors.ir_range = length(f, "sensors.ir.range");
  d.sensors.ir_distance = length(f, "sensors.ir.distance");
  if (d.sensors.ir_distance > d.legs.foot_distance)
    f.fail("sensors.ir.distance", "must not exceed legs.foot.distance (the sensor sits on the tibia)");
  for (int i = 0; i < 3; ++i)
    d.sensors.ir_yaw_deg[i] = f.inRange(std::string("sensors.ir.yaw_deg.") + pairs[i], -90, 90);
  d.sensors.fc_full_scale_n = f.inRange("sensors.foot_contact.full_scale_n", 1e-3, 1e5);
  d.sensors.noise_amplitude = f.inRange("sensors.noise_amplitude", kSensorNoise.lo, kSensorNoise.hi);

  d.contact = {f.inRange("contact.stiffness_n_per_m", 1, 1e10), f.inRange("contact.dissipation_n_s_per_m", 0, 1e7),
               f.inRange("contact.friction", 0, 5), f.inRange("contact.tangential_stiffness_n_per_m", 1, 1e10),
               f.inRange("contact.tangential_damping_n_s_per_m", 0, 1e7),
               length(f, "contact.trunk_sphere_radius"), length(f, "contact.knee_sphere_radius")};

  // The same bounds as the command line's --control-rate and --max-step (model/Bounds.h).
  d.simulation.control_period_s = f.inRange("simulation.control_period_s", kControlPeriodS.lo, kControlPeriodS.hi);
  d.simulation.max_step_s = f.inRange("simulation.max_step_s", kMaxStepS.lo, kMaxStepS.hi);
  d.simulation.gravity = f.inRange("simulation.gravity", kGravity.lo, kGravity.hi);
  d.simulation.start_height = f.inRange("simulation.start_height", 0, 1);
  if (doc.contains("simulation") && doc["simulation"].is_object() && doc["simulation"].contains("contact_normal")) {
    const std::string cn = f.string("simulation.contact_normal");
    if (cn != "implicit" && cn != "explicit") f.fail("simulation.contact_normal", "must be \"implicit\" or \"explicit\"");
    d.simulation.implicit_contact_normal = cn == "implicit";
  }
  for (int m = 0; m < kMotors; ++m) {
    std::string p;
    switch (motorKind(m)) {
      case JointKind::TC: p = "simulation.neutral_command.TC"; break;
      case JointKind::CTr: p = "simulation.neutral_command.CTr"; break;
      case JointKind::FTi: p = "simulation.neutral_command.FTi"; break;
      case JointKind::BJ: p = "simulation.neutral_command.BJ"; break;
    }
    double v;
    if (motorKind(m) == JointKind::TC) {
      const auto& a = f.at(p);
      if (!a.is_array() || a.size() != 3 || !a[legPair(motorLeg(m))].is_number()) f.fail(p, "expected [front, middle, hind]");
      v = a[legPair(motorLeg(m))].get<double>();
    } else {
      v = f.number(p);
    }
    if (v < -1 || v > 1) f.fail(p, "commands must be in [-1, 1]");
    d.simulation.neutral_command[m] = v;
  }
  if (d.simulation.max_step_s > d.simulation.control_period_s)
    f.fail("simulation.max_step_s", "must not exceed simulation.control_period_s");
  return d;
}

}  // namespace amos::model
