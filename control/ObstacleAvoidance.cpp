#include "control/ObstacleAvoidance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace amos::control {

namespace {
// Moves at most one stage of the pending turn into the heading reference.
void nextStage(const AvoidanceParams& p, ObstacleAvoidance& a) {
  const double stage = std::clamp(a.pending_rad, -p.max_stage_rad, p.max_stage_rad);
  a.heading_ref += stage;
  a.pending_rad -= stage;
  a.since_stage = 0;
}
}  // namespace

void checkAvoidance(const AvoidanceParams& p) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("avoidance." + what); };
  if (!(p.trigger > 0.0 && p.trigger <= 1.0)) fail("trigger must be in (0, 1]");
  if (!(std::abs(p.turn_rad) <= 2 * M_PI)) fail("turn_rad must be in [-2 pi, 2 pi]");
  if (!(p.max_stage_rad > 0.0 && p.max_stage_rad <= M_PI / 2)) fail("max_stage_rad must be in (0, pi/2]");
  if (!(p.stage_done_rad > 0.0 && p.stage_done_rad < M_PI / 2)) fail("stage_done_rad must be in (0, pi/2)");
  if (p.stage_timeout_steps < 1) fail("stage_timeout_steps must be >= 1");
  if (p.refractory_steps < 0) fail("refractory_steps must be >= 0");
}

bool ObstacleAvoidance::step(const AvoidanceParams& p, double x0Right, double x0Left, double by_ori) {
  if (since_trigger < (1 << 30)) ++since_trigger;
  if (!p.enabled) return false;
  if (pending_rad != 0.0) {
    if (std::abs(by_ori) < std::sin(p.stage_done_rad)) nextStage(p, *this);
    else if (++since_stage >= p.stage_timeout_steps) pending_rad = 0.0;  // blocked: end the turn here
  }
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
