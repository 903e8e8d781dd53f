// A convergence trial (experiment 1, paper Fig. 8): the robot approaches the obstacle
// again and again while ICO learning strengthens rho1, until rho1 has not changed for
// the convergence time (900 s) or the time budget runs out.
//  - reset mode: after every reflex (the robot ran into the obstacle), success (it got
//    over and advanced `success_distance_m`), fall, lane exit or episode timeout, the
//    robot is put back at the start. The controller keeps running, as the original
//    simulation only moved the robot back: rho1, the CPG and the filters carry over.
//  - autonomous mode: no resets (but after a fall); the reflex signal drives an avoidance
//    turn, so in the arena (terraces, model/Obstacles.cpp) the robot meets a face again and
//    again (paper Video S1). Climbs onto a higher level are counted (successes stay 0);
//    convergence also needs a climb since the last change of rho1 (walking off must not count).
// The loop is sim/Loop.h's; the learning judge (Learning.cpp) keeps the episodes, writes the
// learning curve and puts the robot back through an Arena, the one thing it needs of Simbody.
#pragma once

#include <functional>
#include <string>

#include "control/Controller.h"
#include "model/SimRobot.h"

namespace amos::sim {

struct LearnSpec {
  control::ControllerConfig cfg;  // learning on, mu, c
  model::SimOptions sim;
  double max_time_s = 7200;       // simulated time budget over all approaches
  double episode_limit_s = 300;   // an approach that ends in none of the events
  double success_distance_m = 1.0;
  double lane_half_width_m = 0.5;
  bool autonomous = false;
  std::string curve_path;         // learning curve CSV (empty: none)
};

struct LearnResult;
// Called after every control period with the run so far (time_s, counts, rho1 = the mean of
// both sides now) and the simulated time of rho1's last change: for progress lines.
using LearnProgressFn = std::function<void(const LearnResult& so_far, double last_change_s)>;

struct LearnResult {
  bool converged = false;
  double rho1 = 0;                  // mean of both sides at the end
  double rho1_right = 0, rho1_left = 0;
  // When converged: the time convergence was declared (rho1's last change + the criterion),
  // the convergence time of the study's Fig. 10 and of the original's log (main.cpp); and the
  // time of rho1's last change itself.
  double convergence_time_s = 0;
  double rho1_last_change_s = 0;
  double time_s = 0;                // simulated time used
  int trials = 0;                   // approaches (episodes) started
  int reflexes = 0, successes = 0, falls = 0, lane_exits = 0, timeouts = 0;
  int climbs = 0, turns = 0;        // autonomous mode: climbs onto a higher level, avoidance turns
  double highest_level_m = 0;       // autonomous mode: highest ground the whole trunk stood on
  std::string reason;
};

// What a learning run needs of the simulated robot beyond RobotIO.
class Arena {
 public:
  virtual ~Arena() = default;
  // Back to the start (model::SimRobot::reset(false): the State restored, the sensor
  // noise generator runs on, so approaches differ).
  virtual void restart() = 0;
  virtual double groundAt(double x, double y) const = 0;  // terrain height [m]
};

LearnResult runLearning(const model::Description& desc, const LearnSpec& spec,
                        const LearnProgressFn& on_period = {});

}  // namespace amos::sim
