// Obstacle spec strings -> Terrain. The kinds, their keys and the boxes they make are
// world/'s table (world/ObstacleKinds.h, listed by `amos trial --help` and docs/model.md);
// this turns those plain boxes into the Terrain the contact and the sensors query.
// Unknown kinds or keys and out-of-range values throw std::invalid_argument naming them.
#pragma once

#include <string>

#include "model/Terrain.h"

namespace amos::model {

Terrain makeTerrain(const std::string& spec, double frontX);

}  // namespace amos::model
