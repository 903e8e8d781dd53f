#include "world/ClimbPhases.h"

#include <cmath>
#include <stdexcept>

namespace amos::world {
namespace {

const char* const kNames[kClimbPhases] = {"approach", "front_legs_on", "trunk_over", "hind_legs_up", "walking_on", "walking"};
const char* const kLegs[6] = {"R0", "R1", "R2", "L0", "L1", "L2"};

Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

const char* climbPhaseName(ClimbPhase p) {
  const int i = static_cast<int>(p);
  return i >= 0 && i < kClimbPhases ? kNames[i] : "?";
}

ClimbPhase climbPhaseFromName(const std::string& name) {
  std::string all;
  for (int i = 0; i < kClimbPhases; ++i) {
    if (name == kNames[i]) return static_cast<ClimbPhase>(i);
    all += std::string(i ? ", " : "") + kNames[i];
  }
  throw std::invalid_argument("unknown climb phase '" + name + "' (one of " + all + ")");
}

Vec3d BodyFrame::apply(const Vec3d& v) const {  // v' = v + 2w (u x v) + 2 u x (u x v), u = (qx, qy, qz)
  const Vec3d u{qx, qy, qz};
  Vec3d t = cross(u, v);
  for (double& c : t) c *= 2;
  const Vec3d ut = cross(u, t);
  return {p[0] + v[0] + qw * t[0] + ut[0], p[1] + v[1] + qw * t[1] + ut[1], p[2] + v[2] + qw * t[2] + ut[2]};
}

ClimbFrame climbFrame(const std::function<BodyFrame(const std::string&)>& poseOf, const ClimbGeometry& g) {
  ClimbFrame f;
  f.front_tip_x = poseOf("front").apply({g.front_length, 0, 0})[0];
  f.rear_end_x = poseOf("rear").apply({-g.trunk_length / 2, 0, 0})[0];
  for (int leg = 0; leg < 6; ++leg)  // the foot sits foot_distance along the tibia's outward y axis
    f.foot[leg] = poseOf(std::string(kLegs[leg]) + "_tibia").apply({0, (leg >= 3 ? 1 : -1) * g.foot_distance, 0});
  return f;
}

bool pairOnTop(const ClimbFrame& f, const ClimbSite& s, int pair) {
  // 2 cm beyond the face and 0.6 h up: on the top or high on a drape, never on the floor.
  auto up = [&](const Vec3d& c) { return c[0] > s.face_x + 0.02 && c[2] > 0.6 * s.height + s.foot_radius; };
  return up(f.foot[pair]) && up(f.foot[pair + 3]);
}

ClimbPhaseTracker::ClimbPhaseTracker(const ClimbSite& site)
    : site_(site), phase_(site.obstacle && std::isfinite(site.face_x) ? ClimbPhase::Approach : ClimbPhase::Walking) {}

ClimbPhase ClimbPhaseTracker::update(const ClimbFrame& f) {
  for (bool moved = true; moved;) {
    moved = false;
    bool next = false;
    switch (phase_) {
      case ClimbPhase::Approach: next = f.front_tip_x >= site_.face_x - 0.12; break;
      case ClimbPhase::FrontLegsOn: next = pairOnTop(f, site_, 0); break;
      case ClimbPhase::TrunkOver: next = pairOnTop(f, site_, 1); break;
      case ClimbPhase::HindLegsUp: next = pairOnTop(f, site_, 2); break;
      case ClimbPhase::WalkingOn:
      case ClimbPhase::Walking: break;
    }
    if (next) phase_ = static_cast<ClimbPhase>(static_cast<int>(phase_) + 1), moved = true;
  }
  return phase_;
}

}  // namespace amos::world
