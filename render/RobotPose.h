// The robot at one row of a timeseries.csv: the body poses (<body>_x/_y/_z/_qw/_qx/_qy/_qz)
// turned into 3-D line segments and feet, so that any view (side, top) is a projection.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "plot/SeriesCsv.h"

namespace amos::reports {

// The few lengths the drawing needs, read from the robot description (data/amos2.json).
struct RobotGeometry {
  double trunk_length = 0, front_length = 0, trunk_height = 0, trunk_width = 0;
  double coxa = 0, femur = 0, foot_distance = 0, foot_radius = 0;
};
RobotGeometry readGeometry(const std::string& description_path);  // InputError naming file and field

using V3 = std::array<double, 3>;

struct Pose {
  V3 p{};
  double qw = 1, qx = 0, qy = 0, qz = 0;
  V3 apply(const V3& v) const;  // p + R(q) v
};
Pose poseAt(const CsvTable& ts, std::size_t row, const std::string& body);  // InputError on a missing column

// Parts, in drawing order from back to front of the side view.
enum RobotPart { kRightLegs = 0, kLeftLegs = 1, kTrunk = 2, kTrunkPlan = 3 };  // kTrunk: x-z outlines, kTrunkPlan: x-y
struct Segment3 {
  int part;
  V3 a, b;
};
struct Foot {
  int part;  // kRightLegs or kLeftLegs
  V3 c;
};
struct RobotShape {
  std::vector<Segment3> segments;  // coxa, femur, tibia of each leg; both trunk outlines
  std::vector<Foot> feet;
};
// Each leg segment from its body's origin along its ±y axis (left legs +y); the rear and
// front trunk segments as outlines in their x-z planes (± height/2, for side views) and in
// their x-y planes (± width/2, for top views).
RobotShape robotShapeAt(const CsvTable& ts, std::size_t row, const RobotGeometry& g);

// Throws InputError naming the file when a column the drawing needs is absent, or (checkPoseRows)
// naming file and line when time does not increase or a pose value is not finite.
void requirePoseColumns(const CsvTable& ts);
void checkPoseRows(const CsvTable& ts);

}  // namespace amos::reports
