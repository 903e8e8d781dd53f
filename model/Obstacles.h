// Obstacle spec strings -> Terrain. Every obstacle of the study:
//   none
//   step:h=0.08[,d=0.5,length=1.0]          box of height h across the lane
//   pen:h=0.08[,d=0.75,thickness=0.6]        square ring of walls around the start
//   hetero:left=0.05,right=0.08[,d=0.5]      two heights, left/right half of the lane
//   slanted:h=0.08[,angle=45,d=0.5]          box turned by `angle` degrees about the
//                                            vertical, so its face meets the lane obliquely
//   valley:h=0.08,centre=0.05[,centre_width=0.3,slope_width=0.3,d=0.5]
//                                            sides of height h declining to a lower centre box
//   stairs:h=0.06,lengths=0.4/0.2/0.1[,d=0.5] steps of height h and the given lengths
//   ramp:h=0.11[,length=0.3,d=0.5]           box of height h whose front is covered by a slope
//                                            (the "carpet") starting `length` before it
// Lengths in metres, angles in degrees. d is the distance from the robot's front face at
// the start (x = frontX) to the obstacle's front face. Unknown names or keys and
// out-of-range values throw std::invalid_argument with a message naming them.
#pragma once

#include <string>

#include "model/Terrain.h"

namespace amos::model {

constexpr double kLaneHalfWidth = 1.0;  // obstacles span y in [-1, 1]

Terrain makeTerrain(const std::string& spec, double frontX);
// The help text listing every kind and key (for `amos trial --help`).
std::string obstacleHelp();

}  // namespace amos::model
