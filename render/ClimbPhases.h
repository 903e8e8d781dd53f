// The course of a climb, found in the body poses of a trial's timeseries.csv against its
// obstacle's profile: the instants the climbing picture draws and the phase of every row.
#pragma once

#include <cstddef>
#include <string>

#include "render/Climb.h"
#include "render/RobotPose.h"

namespace amos::reports {

// Row indices; kNever where the trial never got there.
struct ClimbInstants {
  static constexpr std::size_t kNever = static_cast<std::size_t>(-1);
  bool obstacle = false;       // the profile is known and has a face
  std::size_t approach = kNever;  // the front tip 12 cm before the face
  std::size_t lean = kNever;      // the largest BJ angle from approach until the front legs are on top
  std::size_t top = kNever;       // both front feet beyond the face and above 0.6 h
  std::size_t flex = kNever;      // the smallest BJ angle from top until the hind end passes the face
  std::size_t over = kNever;      // the hind end beyond the face
};
ClimbInstants findClimbInstants(const CsvTable& ts, const RobotGeometry& g, const ObstacleProfile& profile);

// The phase of a row: "approach" until the front tip is 12 cm before the face, "lean" until
// the front legs are on top, "climb" until the hind end is over the face, "over" after;
// "walking" when there is no obstacle to climb.
std::string climbPhase(const ClimbInstants& c, std::size_t row);

}  // namespace amos::reports
