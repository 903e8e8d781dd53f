#include "control/ObstacleAvoidance.h"

#include <algorithm>
#include <cmath>

namespace amos::control {

namespace {
// Moves at most one stage of the pending turn into the heading reference.
void nextStage(const AvoidanceParams& p, ObstacleAvoidance& a) {
  const double stage = std::clamp(a.pending_rad, -p.max_stage_rad, p.max_stage_rad);
  a.heading_ref += stage;
  a.pending_rad -= stage;
}
}  // namespace

bool ObstacleAvoidance::step(const AvoidanceParams& p, double x0Right, double x0Left, double by_ori) {
  if (since_trigger < (1 << 30)) ++since_trigger;
  if (!p.enabled) return false;
  if (pending_rad != 0.0 && std::abs(by_ori) < std::sin(p.stage_done_rad)) nextStage(p, *this);
  if (x0Right == 0.0 && x0Left == 0.0 && pending_rad == 0.0 && since_trigger >= p.refractory_steps) armed = true;
  if (!armed || (x0Right <= p.trigger && x0Left <= p.trigger)) return false;
  // Yaw is counter-clockwise positive: an obstacle on the right -> turn left (+).
  pending_rad = x0Right >= x0Left ? p.turn_rad : -p.turn_rad;
  nextStage(p, *this);
  armed = false;
  since_trigger = 0;
  ++turns;
  return true;
}

}  // namespace amos::control
