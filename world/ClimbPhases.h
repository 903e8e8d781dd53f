// The phases of a climb, from the robot's physical state against the obstacle: one
// definition for the energy split of a trial (sim/PhaseObserver.h, online) and for the
// pictures and animation of its time series (render/ClimbPhases.h, offline).
//
//   approach       from the start until the front tip is 12 cm before the face
//   front_legs_on  until both front feet are on the obstacle (beyond the face, above 0.6 h)
//   trunk_over     until both middle feet are on it: the trunk moves over the face
//   hind_legs_up   until both hind feet are on it
//   walking_on     from then to the end
//   walking        the whole trial when there is no obstacle (no face) to climb
//
// Phases only advance, and are judged from the state at the end of a control period (one row
// of timeseries.csv): that period belongs to the phase its end state shows. A frame may pass
// several boundaries at once; the phases skipped are reached with no period in them.
#pragma once

#include <array>
#include <functional>
#include <string>

namespace amos::world {

enum class ClimbPhase { Approach = 0, FrontLegsOn, TrunkOver, HindLegsUp, WalkingOn, Walking };
constexpr int kClimbPhases = 6;
const char* climbPhaseName(ClimbPhase p);
// Throws std::invalid_argument naming the text and the valid names.
ClimbPhase climbPhaseFromName(const std::string& name);
// The phases of a trial with an obstacle, in their order.
constexpr std::array<ClimbPhase, 5> kClimbOrder = {ClimbPhase::Approach, ClimbPhase::FrontLegsOn, ClimbPhase::TrunkOver,
                                                   ClimbPhase::HindLegsUp, ClimbPhase::WalkingOn};

using Vec3d = std::array<double, 3>;

// A body's pose in the ground frame (x forward, z up), as timeseries.csv writes it.
struct BodyFrame {
  Vec3d p{};
  double qw = 1, qx = 0, qy = 0, qz = 0;
  Vec3d apply(const Vec3d& v) const;  // p + R(q) v
};

// The lengths the landmarks need (data/amos2.json).
struct ClimbGeometry {
  double trunk_length = 0, front_length = 0, foot_distance = 0, foot_radius = 0;
};

// The landmarks the phases are judged from, at one instant.
struct ClimbFrame {
  double front_tip_x = 0;  // the front segment's tip
  double rear_end_x = 0;   // the rear segment's end
  std::array<Vec3d, 6> foot{};  // foot-sphere centres, legs R0 R1 R2 L0 L1 L2
};
// poseOf(body) gives the pose of "front", "rear" and "R0_tibia" ... "L2_tibia".
ClimbFrame climbFrame(const std::function<BodyFrame(const std::string&)>& poseOf, const ClimbGeometry& g);

// The obstacle as the phases see it: its face (the foot of a ramp or drape) and the top the
// feet must reach (world::ObstacleProfile's face_x and height). No face: "walking".
struct ClimbSite {
  bool obstacle = false;
  double face_x = 0, height = 0, foot_radius = 0;
};

// Both feet of a pair (0 front R0/L0, 1 middle R1/L1, 2 hind R2/L2) on the obstacle.
bool pairOnTop(const ClimbFrame& f, const ClimbSite& s, int pair);

// Follows a trial frame by frame.
class ClimbPhaseTracker {
 public:
  explicit ClimbPhaseTracker(const ClimbSite& site);
  // The phase of this frame (the next frame of the trial).
  ClimbPhase update(const ClimbFrame& f);
  ClimbPhase phase() const { return phase_; }

 private:
  ClimbSite site_;
  ClimbPhase phase_;
};

}  // namespace amos::world
