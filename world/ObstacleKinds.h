// The table of the study's obstacle kinds: for each, its keys (with defaults and ranges),
// its line in --help, the boxes it makes and its face, its side profile for the report's
// pictures, its heights and its label in the report's tables. model/ turns the boxes into
// Simbody bodies, reports/ draws the profiles, the experiments read the heights; a new kind
// is one entry here (ObstacleKinds.cpp) plus its tests. The functions over the table (spec
// string in, boxes/profile/height out): world/Obstacles.h.
#pragma once

#include <string>
#include <vector>

#include "world/Box.h"
#include "world/ObstacleSpec.h"
#include "world/Profile.h"

namespace amos::world {

struct Obstacle {
  std::vector<Box> boxes;
  double faceX = 0;  // x of the first obstacle face met walking forward (0 if none)
};

struct ObstacleKind {
  std::string name;
  std::vector<KeySpec> keys;  // in --help's order: the required ones first
  std::string help;           // after the syntax in --help ('\n': a continuation line); may be empty
  // Boxes and face of a spec whose keys are declared; refuses (spec.fail) what the kind
  // forbids. frontX: the robot's front face at the start; d is measured from there.
  Obstacle (*build)(const ObstacleSpec& spec, double frontX);
  // The side profile and plan polygons of a spec `build` accepted.
  void (*profile)(const ObstacleSpec& spec, double frontX, ObstacleProfile& out);
  // The top the front legs should reach (the profile's height; hetero: the lower half).
  double (*climbHeight)(const ObstacleSpec& spec);
  // The keys that are heights for the learned-weights lookup (lookupHeight): the highest.
  std::vector<std::string> heightKeys;
  // Its label in the report's tables, {key}: that key in cm; empty: the spec itself.
  std::string shortLabel;
};

// In the order of --help and of the "known:" list.
const std::vector<ObstacleKind>& obstacleKinds();
const ObstacleKind* findObstacleKind(const std::string& name);  // nullptr if none

}  // namespace amos::world
