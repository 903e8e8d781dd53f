// An obstacle drawn in two dimensions, for the report's pictures: its side profile at the
// lane centre (x forward, z up) and its plan (x forward, y left), as polygons.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace amos::world {

struct ProfilePolygon {
  std::vector<std::pair<double, double>> pts;
  bool secondary = false;  // drawn lighter: the other half (hetero), the sides (valley), slopes in the plan
  std::string label;
};

struct ObstacleProfile {
  std::string kind;
  bool known = true;       // false: a kind the table does not have (not drawn)
  double face_x = 0;       // where the climb starts (the face, or the foot of a ramp); NaN: none
  double height = 0;       // the top the front legs should reach (climbHeight)
  std::vector<ProfilePolygon> polygons;  // side profile
  std::vector<ProfilePolygon> plan;      // top view
};

}  // namespace amos::world
