#include "app/Learning.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>

#include "app/AtomicFile.h"

namespace amos::app {

LearnResult runLearning(const model::Description& desc, const LearnSpec& spec, const LearnProgressFn& on_period) {
  control::ControllerConfig cfg = spec.cfg;
  cfg.ico.learning = true;
  cfg.avoidance.enabled = spec.autonomous;
  control::Controller controller(cfg);
  model::SimRobot robot(desc, spec.sim);

  std::optional<PartFile> curve;
  if (!spec.curve_path.empty()) {
    curve.emplace(spec.curve_path);
    curve->out() << std::setprecision(9)
                 << "time_s,trial,rho1_right,rho1_left,x1_right,x1_left,x0_right,x0_left,bj_output,us_right,us_left,"
                    "trunk_x_m,trunk_y_m,yaw_rad,event\n";
  }
  LearnResult r;
  double offset = 0;     // simulated time of the previous episodes (the robot's clock restarts)
  double lastChange = 0;
  double rhoBefore = 0;
  bool armed = true;     // a reflex counts once x0 has decayed since the last one
  r.trials = 1;
  TrunkPose start = robot.trunkPose();
  double episodeStart = 0;
  // Autonomous mode counts a climb whenever the ground under the whole trunk (its centre
  // and its rear end) rises to a higher level: arena terraces; walking back down and up
  // again counts again, a front that gets up and slides back does not. It converges only
  // when the robot climbed at least once while rho1 stayed unchanged.
  constexpr double kClimbRise = 0.005;  // [m], below the arena's smallest step (1 cm)
  const double rearHalf = desc.trunk.length / 2;
  auto groundUnderTrunk = [&](const TrunkPose& q) {
    return std::min(robot.terrain().heightAt(q.x, q.y),
                    robot.terrain().heightAt(q.x - rearHalf * std::cos(q.yaw), q.y - rearHalf * std::sin(q.yaw)));
  };
  double level = groundUnderTrunk(start);
  int climbsSinceChange = 0;
  while (true) {
    const SensorFrame s = robot.sense();
    const MotorFrame m = controller.step(s);
    robot.command(m);
    try {
      robot.advance();
    } catch (const model::Diverged& e) {
      r.reason = std::string("simulation diverged: ") + e.what();
      break;
    }
    const control::ControllerOutputs& o = controller.outputs();
    const double t = offset + robot.time();
    const double rho = 0.5 * (o.rho1[0] + o.rho1[1]);
    if (rho != rhoBefore) lastChange = t, rhoBefore = rho, climbsSinceChange = 0;

    const TrunkPose p = robot.trunkPose();
    const double progress = p.x - start.x;
    const char* event = "";
    if (!armed && std::max(o.x0[0], o.x0[1]) < 0.1) armed = true;
    if (o.reflex && armed) event = "reflex", ++r.reflexes, armed = false;
    else if (std::abs(p.roll) > M_PI / 3 || std::abs(p.pitch) > M_PI / 3) event = "fell", ++r.falls;
    else if (!spec.autonomous && std::abs(p.y - start.y) > spec.lane_half_width_m) event = "left-lane", ++r.lane_exits;
    else if (!spec.autonomous && progress >= spec.success_distance_m) event = "success", ++r.successes;
    else if (!spec.autonomous && t - episodeStart >= spec.episode_limit_s) event = "timeout", ++r.timeouts;
    else if (spec.autonomous) {
      const double ground = groundUnderTrunk(p);
      if (ground > level + kClimbRise) event = "climbed", ++r.climbs, ++climbsSinceChange;
      if (std::abs(ground - level) > kClimbRise) level = ground;
      r.highest_level_m = std::max(r.highest_level_m, level);
    }
    if (curve)
      curve->out() << t << ',' << r.trials << ',' << o.rho1[0] << ',' << o.rho1[1] << ',' << o.x1[0] << ',' << o.x1[1] << ','
                   << o.x0[0] << ',' << o.x0[1] << ',' << o.bj << ',' << s.us[0] << ',' << s.us[1] << ',' << progress << ','
                   << p.y - start.y << ',' << p.yaw << ',' << event << '\n';

    r.time_s = t;
    if (on_period) {
      r.rho1 = rho;
      on_period(r, lastChange);
    }
    if (t - lastChange >= cfg.convergence_time_s && (!spec.autonomous || climbsSinceChange > 0)) {
      r.converged = true;
      r.convergence_time_s = lastChange;
      r.reason = "rho1 unchanged for " + std::to_string(cfg.convergence_time_s) + " s";
      break;
    }
    if (t >= spec.max_time_s) {
      r.reason = "time budget of " + std::to_string(spec.max_time_s) + " s used up before convergence";
      break;
    }
    // Reset mode: every event puts the robot back. Autonomous: only a fall does.
    if (*event && (!spec.autonomous || std::string(event) == "fell")) {
      offset += robot.time();
      robot.reset(false);  // the noise generator runs on, so approaches differ
      start = robot.trunkPose();
      level = groundUnderTrunk(start);
      episodeStart = offset;
      ++r.trials;
    }
  }
  r.turns = controller.state().avoid.turns;
  r.rho1_right = controller.outputs().rho1[0];
  r.rho1_left = controller.outputs().rho1[1];
  r.rho1 = 0.5 * (r.rho1_right + r.rho1_left);
  if (curve) curve->commit();
  return r;
}

}  // namespace amos::app
