#include "model/Obstacles.h"

#include "world/Obstacles.h"

namespace amos::model {

Terrain makeTerrain(const std::string& spec, double frontX) {
  const world::Obstacle o = world::makeObstacle(spec, frontX);
  Terrain t;
  t.spec = spec;
  for (const world::Box& b : o.boxes) {
    const world::Mat3& R = b.R;
    t.addBox(SimTK::Vec3(b.centre[0], b.centre[1], b.centre[2]), SimTK::Vec3(b.half[0], b.half[1], b.half[2]),
             SimTK::Rotation(SimTK::Mat33(R[0][0], R[0][1], R[0][2], R[1][0], R[1][1], R[1][2], R[2][0], R[2][1], R[2][2]),
                             true),
             b.label, b.friction);
  }
  t.faceX = o.faceX;
  return t;
}

}  // namespace amos::model
