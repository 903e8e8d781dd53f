// The climbing picture: a side view of the robot at a few instants of one trial, drawn from
// the body poses of its timeseries.csv over the side profile of its obstacle.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "plot/SeriesCsv.h"
#include "render/RobotPose.h"
#include "world/Obstacles.h"

namespace amos::reports {

// Side profile (x forward, z up) of an obstacle spec at the lane centre and its plan (x
// forward, y left), from world/'s table of obstacle kinds: obstacleProfile(spec, front_x),
// front_x the robot's front face at the start (half the trunk length); known = false for a
// kind the table does not have (a notice says so); throws std::invalid_argument on a spec
// the model refuses.
using world::ObstacleProfile;
using world::ProfilePolygon;
using world::obstacleProfile;

struct ClimbPicture {
  std::string csv;          // the segments drawn
  std::string script_body;  // gnuplot commands (multiplot), data file climb.csv
  int width = 0, height = 0;
  std::string caption;      // which trial, which instants
  std::vector<std::string> notices;
};
// label: the trial as the caption names it; summary: its summary.json (null when absent).
ClimbPicture makeClimbPicture(const std::string& label, const nlohmann::json& summary, const CsvTable& ts,
                              const RobotGeometry& g, const ObstacleProfile& profile);

}  // namespace amos::reports
