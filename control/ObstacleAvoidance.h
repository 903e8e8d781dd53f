// Obstacle avoidance for autonomous learning without resets (paper Video S1). When the
// reflex signal x0 of either US side exceeds the trigger (0.9: the robot ran into the
// obstacle), the heading reference of the VRN heading hold is turned away from that
// side (from the side with the larger x0; ties turn left). The VRN steer inputs then
// execute the turn. The default turn is half a revolution, so in the arena the robot
// walks back across it and meets the opposite face head-on, as a reset would put it
// (a quarter turn led it along the face into a corner, where the US saw the walls
// obliquely and the reflex never fired again). The heading hold senses -sin(error),
// which vanishes at a half turn, so the turn is made in stages of at most max_stage_rad,
// the next once the heading is within stage_done_rad of the current reference.
// The stages are at most a quarter turn, so the heading error stays within about ±π/2,
// where -sin(error) is a faithful measure of it. A stage the heading does not follow
// within stage_timeout_steps (the robot is blocked) ends the turn where it is, so
// avoidance never stays locked. Re-triggering waits until both reflexes are back at 0,
// the turn is complete and at least refractory_steps have passed.
#pragma once

namespace amos::control {

struct AvoidanceParams {
  bool enabled = false;
  double trigger = 0.9;                        // x0 level that triggers a turn
  double turn_rad = 3.141592653589793;         // heading change per avoidance turn
  double max_stage_rad = 1.5707963267948966;   // largest change of the reference at once
  double stage_done_rad = 0.35;                // heading error at which the next stage starts
  int stage_timeout_steps = 1500;  // a stage not reached by then ends the turn (wave: ~330 per quarter)
  int refractory_steps = 100;
};

// Throws std::invalid_argument naming the field for values outside their ranges.
void checkAvoidance(const AvoidanceParams& p);

struct ObstacleAvoidance {
  double heading_ref = 0.0;  // [rad], used by fromSensorFrame()
  double pending_rad = 0.0;  // rest of the current turn, not yet in heading_ref (signed)
  int since_stage = 0;       // steps since the current stage began
  int since_trigger = 1 << 30;
  bool armed = true;
  int turns = 0;
  // by_ori: the heading sensor, -sin(yaw - heading_ref). Returns true when a turn was
  // triggered in this step.
  bool step(const AvoidanceParams& p, double x0Right, double x0Left, double by_ori);
};

}  // namespace amos::control
