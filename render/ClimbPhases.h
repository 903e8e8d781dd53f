// The course of a climb, found in the body poses of a trial's timeseries.csv against its
// obstacle's profile: the instants the climbing picture draws and the phase of every row.
// The phases are world/ClimbPhases.h's, the ones the trial's energy is split by.
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "render/Climb.h"
#include "render/RobotPose.h"
#include "world/ClimbPhases.h"

namespace amos::reports {

// Row indices; kNever where the trial never got there.
struct ClimbInstants {
  static constexpr std::size_t kNever = static_cast<std::size_t>(-1);
  bool obstacle = false;  // the profile is known and has a face
  // The first row of each phase (world::ClimbPhase order); kNever if not reached.
  std::array<std::size_t, world::kClimbPhases> start{kNever, kNever, kNever, kNever, kNever, kNever};
  std::size_t approach = kNever;  // the front tip 12 cm before the face (front_legs_on begins)
  std::size_t lean = kNever;      // the largest BJ angle from approach until the front legs are on top
  std::size_t top = kNever;       // both front feet on the obstacle (trunk_over begins)
  std::size_t flex = kNever;      // the smallest BJ angle from top until the hind end passes the face
  std::size_t over = kNever;      // the hind end beyond the face
};
// The landmarks of one row (world::climbFrame over its body poses).
world::ClimbFrame climbFrameAt(const CsvTable& ts, std::size_t row, const RobotGeometry& g);
// The phase site of a profile: its face and height, the feet's radius.
world::ClimbSite climbSite(const ObstacleProfile& profile, const RobotGeometry& g);
ClimbInstants findClimbInstants(const CsvTable& ts, const RobotGeometry& g, const ObstacleProfile& profile);

// The phase of a row (world::climbPhaseName): the last phase begun at or before it.
std::string climbPhase(const ClimbInstants& c, std::size_t row);

}  // namespace amos::reports
