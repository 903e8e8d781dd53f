#include "control/ObstacleAvoidance.h"

namespace amos::control {

bool ObstacleAvoidance::step(const AvoidanceParams& p, double x0Right, double x0Left) {
  if (since_trigger < (1 << 30)) ++since_trigger;
  if (!p.enabled) return false;
  if (x0Right == 0.0 && x0Left == 0.0 && since_trigger >= p.refractory_steps) armed = true;
  if (!armed || (x0Right <= p.trigger && x0Left <= p.trigger)) return false;
  // Yaw is counter-clockwise positive: an obstacle on the right -> turn left (+).
  heading_ref += x0Right >= x0Left ? p.turn_rad : -p.turn_rad;
  armed = false;
  since_trigger = 0;
  ++turns;
  return true;
}

}  // namespace amos::control
