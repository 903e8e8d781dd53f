// world/ — the study's world as plain C++17 (no Simbody, no other amos folder): obstacle
// kinds as one table (ObstacleKinds.h) and the gaits (Gaits.h). model/ builds bodies from
// its boxes, reports/ draws its profiles, app/ reads its heights; see world/README.md.
//
// The functions over the obstacle table, from a spec string "kind:k=v,..." (the kinds and
// their keys: obstacleHelp(), docs/model.md). Lengths in metres, angles in degrees; d is the
// distance from the robot's front face at the start (x = frontX) to the obstacle's face.
#pragma once

#include <string>

#include "world/ObstacleKinds.h"

namespace amos::world {

// The boxes and face of a spec; unknown kinds or keys, missing keys and out-of-range
// values throw std::invalid_argument naming them. "" is none.
Obstacle makeObstacle(const std::string& spec, double frontX);

// The side profile and plan of a spec (faceX from makeObstacle, height climbHeight);
// a kind the table does not have gives known = false; a refused spec throws as makeObstacle.
ObstacleProfile obstacleProfile(const std::string& spec, double frontX);

// The height for the learned-weights lookup [m]: the highest of the kind's height keys
// (hetero: the higher half; the others h; none: 0). Read leniently, since the experiment
// grid and `trial --weights` ask before the spec is checked: an unknown kind counts h, a key
// that is no number is skipped. Throws std::invalid_argument for a spec without a height.
double lookupHeight(const std::string& spec);

// The --help text listing every kind with its keys and defaults.
std::string obstacleHelp();
// "none, step, ...": every kind, in the table's order.
std::string obstacleKindNames();
// The short label of a spec in the report's tables ("box 8 cm"); the spec itself for kinds
// without one. Lenient: a missing key shows as "?".
std::string shortObstacleLabel(const std::string& spec);

}  // namespace amos::world
