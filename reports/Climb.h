// The climbing picture: a side view of the robot at a few instants of one trial, drawn from
// the body poses of its timeseries.csv over the side profile of its obstacle.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "reports/Inputs.h"
#include "reports/RobotPose.h"

namespace amos::reports {

// Side profile (x forward, z up) of an obstacle spec as in docs/model.md, at the lane centre,
// and its plan (x forward, y left): the footprints seen from above.
struct ProfilePolygon {
  std::vector<std::pair<double, double>> pts;
  bool secondary = false;  // drawn lighter: the other half (hetero) or the sides (valley)
  std::string label;
};
struct ObstacleProfile {
  std::string kind;
  bool known = true;       // false: kind not drawn (a notice says so)
  double face_x = 0;       // where the climb starts (the face, or the foot of a ramp)
  double height = 0;       // the top the front legs should reach
  std::vector<ProfilePolygon> polygons;  // side profile
  std::vector<ProfilePolygon> plan;      // top view; secondary: slopes (drape, ramp, valley sides)
};
// front_x: the robot's front face at the start (half the trunk length). Throws
// std::invalid_argument on a malformed spec.
ObstacleProfile obstacleProfile(const std::string& spec, double front_x);

struct ClimbPicture {
  std::string csv;          // the segments drawn
  std::string script_body;  // gnuplot commands (multiplot), data file climb.csv
  int width = 0, height = 0;
  std::string caption;      // which trial, which instants
  std::vector<std::string> notices;
};
ClimbPicture makeClimbPicture(const TrialOutput& trial, const CsvTable& ts, const RobotGeometry& g,
                              const ObstacleProfile& profile);

}  // namespace amos::reports
