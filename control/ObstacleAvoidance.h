// Obstacle avoidance for autonomous learning without resets (paper Video S1). When the
// reflex signal x0 of either US side exceeds the trigger (0.9: the robot ran into the
// obstacle), the heading reference of the VRN heading hold is turned away from that
// side (from the side with the larger x0; ties turn left). The VRN steer inputs then
// execute the turn; after it the robot walks on and meets the obstacle again, learning
// each time. Re-triggering waits until both reflexes are back at 0 and at least
// refractory_steps have passed.
#pragma once

namespace amos::control {

struct AvoidanceParams {
  bool enabled = false;
  double trigger = 0.9;          // x0 level that triggers a turn
  double turn_rad = 1.5707963267948966;  // heading change per avoidance turn
  int refractory_steps = 100;
};

struct ObstacleAvoidance {
  double heading_ref = 0.0;  // [rad], used by fromSensorFrame()
  int since_trigger = 1 << 30;
  bool armed = true;
  int turns = 0;
  // Returns true when a turn was triggered in this step.
  bool step(const AvoidanceParams& p, double x0Right, double x0Left);
};

}  // namespace amos::control
