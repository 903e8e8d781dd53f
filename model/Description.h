// The immutable description of AMOS II (geometry, masses, joints, servos, sensors,
// contact, simulation settings), read from data/amos2.json. SimRobot builds its
// Simbody System from it; nothing in it changes while a trial runs.
#pragma once

#include <array>
#include <string>

namespace amos::model {

struct Segment {
  double length = 0, radius = 0, mass = 0;
};

struct UsMount {
  std::string name;
  std::array<double, 3> position{};  // in the front segment's frame [m]
  double yaw_deg = 0, pitch_deg = 0;
};

struct Description {
  std::string name;
  std::string source;  // the file it was read from

  struct {
    double length, width, height, front_length, mass;
  } trunk{};

  struct {
    std::array<double, 3> mount_x{};  // front, middle, hind [m from trunk middle]
    double mount_z = 0;
    Segment shoulder, coxa, femur, tibia;
    double foot_radius = 0, foot_distance = 0, foot_mass = 0;
  } legs;

  struct {
    std::array<std::array<double, 2>, 3> tc{};  // per pair (front, middle, hind) [rad]
    std::array<double, 2> ctr{}, fti{}, bj{};   // [rad]
  } joints;

  struct {
    double stall_torque_nm, no_load_speed_rad_s, position_gain_per_rad, bj_gear_ratio;
    double stop_stiffness, stop_dissipation;
    double gear_ratio, rotor_inertia;
    // Rotor inertia seen at the joint, N^2 J (times the BJ's extra gear squared).
    double reflectedInertia(bool bj) const {
      const double n = gear_ratio * (bj ? bj_gear_ratio : 1.0);
      return rotor_inertia * n * n;
    }
  } servo{};

  struct {
    double us_range, us_beam_half_angle_deg;
    int us_beam_rays;
    std::array<UsMount, 2> us;  // right, left
    double ir_range, ir_distance;
    std::array<double, 3> ir_yaw_deg;
    double fc_full_scale_n;
    double noise_amplitude;
  } sensors{};

  struct {
    double stiffness, dissipation, friction, tangential_stiffness, tangential_damping;
    double trunk_sphere_radius, knee_sphere_radius;
  } contact{};

  struct {
    double control_period_s, max_step_s, gravity, start_height;
    // The contacts' normal spring-damper in the step: explicit (the default: what the
    // study's results were made with; distorts climbs from ~2 ms on) or implicit
    // (linearised; still walks at 9.3 ms, where explicit blows up). docs/model.md, "Integration".
    bool implicit_contact_normal = false;
    std::array<double, 19> neutral_command;  // standing posture, motor order
  } simulation{};

  double totalMass() const;
  double legMass() const;
  // Joint range [rad] of motor m (study motor order, see robot/RobotIO.h).
  std::array<double, 2> range(int motor) const;
  // Command in [-1, 1] -> joint angle [rad], linear over the range (and back).
  double commandToAngle(int motor, double cmd) const;
  double angleToCommand(int motor, double angle) const;
};

// Reads and validates a description file; throws std::runtime_error naming the file
// and the offending field ("data/amos2.json: trunk.mass: must be > 0").
Description loadDescription(const std::string& path);
// The file shipped with amos: amos2.json in amos::dataDir() ($AMOS_DATA_DIR, the installed
// share/amos, or the source tree's data/).
std::string defaultDescriptionPath();
std::string dataDir();  // amos::dataDir()

}  // namespace amos::model
