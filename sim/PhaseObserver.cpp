#include "sim/PhaseObserver.h"

#include <cmath>
#include <map>
#include <stdexcept>

#include "world/Obstacles.h"

namespace amos::sim {
namespace {

world::ClimbSite siteFor(const model::SimRobot& robot) {
  const model::Description& d = robot.description();
  const std::string& spec = robot.terrain().spec;
  // The profile the pictures use (render/Climb.h), so both find the same face and height.
  const world::ObstacleProfile p = world::obstacleProfile(spec.empty() ? "none" : spec, d.trunk.length / 2);
  world::ClimbSite s;
  s.obstacle = p.known && std::isfinite(p.face_x) && spec != "none" && !spec.empty();
  s.face_x = p.face_x, s.height = p.height, s.foot_radius = d.legs.foot_radius;
  return s;
}

}  // namespace

PhaseObserver::PhaseObserver(const model::SimRobot& robot, const EnergyObserver& energy)
    : sim_(robot),
      energy_(energy),
      geometry_{robot.description().trunk.length, robot.description().trunk.front_length,
                robot.description().legs.foot_distance, robot.description().legs.foot_radius},
      site_(siteFor(robot)),
      tracker_(site_) {}

void PhaseObserver::start(const RobotIO& robot) {
  tracker_ = world::ClimbPhaseTracker(site_);
  split_.start(robot.time(), energy_.accumulator());
  split_.enter(world::climbPhaseName(tracker_.phase()));  // reached at the start, even if the first period passes it
}

void PhaseObserver::afterPeriod(const RobotIO& robot, const SensorFrame&, const MotorFrame&) {
  std::map<std::string, world::BodyFrame> poses;
  for (const model::BodyPose& b : sim_.bodyPoses()) {
    world::BodyFrame f;
    f.p = {b.x, b.y, b.z}, f.qw = b.qw, f.qx = b.qx, f.qy = b.qy, f.qz = b.qz;
    poses[b.name] = f;
  }
  const world::ClimbFrame frame = world::climbFrame(
      [&](const std::string& body) {
        const auto it = poses.find(body);
        if (it == poses.end()) throw std::logic_error("PhaseObserver: the robot has no body '" + body + "'");
        return it->second;
      },
      geometry_);
  const int before = static_cast<int>(tracker_.phase());
  const int now = static_cast<int>(tracker_.update(frame));
  for (int p = before + 1; p < now; ++p) split_.enter(world::climbPhaseName(static_cast<world::ClimbPhase>(p)));
  split_.addPeriod(world::climbPhaseName(static_cast<world::ClimbPhase>(now)), robot.time(), energy_.accumulator());
}

void PhaseObserver::summarize(nlohmann::json& j) const { j["phases"] = energetics::toJson(split_.phases()); }

}  // namespace amos::sim
