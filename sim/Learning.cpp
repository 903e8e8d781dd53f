#include "sim/Learning.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>

#include "records/AtomicFile.h"
#include "sim/Loop.h"
#include "sim/NeuralController.h"
#include "common/Number.h"

namespace amos::sim {
namespace {

class SimArena : public Arena {
 public:
  explicit SimArena(model::SimRobot& r) : r_(r) {}
  void restart() override { r_.reset(false); }
  double groundAt(double x, double y) const override { return r_.terrain().heightAt(x, y); }

 private:
  model::SimRobot& r_;
};

// The episodes of a learning run: events, counts, the learning curve, convergence and the
// resets, after every period.
class LearningJudge : public Judge {
 public:
  LearningJudge(const LearnSpec& spec, double convergence_time_s, double trunk_length_m,
                control::Controller& controller, Arena& arena, std::ostream* curve,
                const LearnProgressFn& on_period, LearnResult& r)
      : spec_(spec), convergence_(convergence_time_s), rearHalf_(trunk_length_m / 2), c_(controller), arena_(arena),
        curve_(curve), on_period_(on_period), r_(r) {}

  void start(const RobotIO& robot) override {
    r_.trials = 1;
    start_ = robot.trunkPose();
    level_ = groundUnderTrunk(start_);
  }

  Verdict judge(const RobotIO& robot, const SensorFrame& s, const MotorFrame&) override {
    const control::ControllerOutputs& o = c_.outputs();
    const double t = offset_ + robot.time();
    const double rho = 0.5 * (o.rho1[0] + o.rho1[1]);
    if (rho != rhoBefore_) lastChange_ = t, rhoBefore_ = rho, climbsSinceChange_ = 0;

    const TrunkPose p = robot.trunkPose();
    const double progress = p.x - start_.x;
    const char* event = "";
    if (!armed_ && std::max(o.x0[0], o.x0[1]) < 0.1) {
      armed_ = true;
      // Autonomous learning turns away instead of a reset: the latches are cleared once the
      // robot is away from the obstacle (x0 decayed on both sides), not while it still faces it.
      if (spec_.autonomous && c_.config().harness == control::Harness::Original) c_.clearReflexLatches();
    }
    if (o.reflex && armed_) {
      event = "reflex", ++r_.reflexes, armed_ = false;
    } else if (std::abs(p.roll) > M_PI / 3 || std::abs(p.pitch) > M_PI / 3) event = "fell", ++r_.falls;
    else if (!spec_.autonomous && std::abs(p.y - start_.y) > spec_.lane_half_width_m) event = "left-lane", ++r_.lane_exits;
    else if (!spec_.autonomous && progress >= spec_.success_distance_m) event = "success", ++r_.successes;
    else if (!spec_.autonomous && t - episodeStart_ >= spec_.episode_limit_s) event = "timeout", ++r_.timeouts;
    else if (spec_.autonomous) {
      const double ground = groundUnderTrunk(p);
      if (ground > level_ + kClimbRise) event = "climbed", ++r_.climbs, ++climbsSinceChange_;
      if (std::abs(ground - level_) > kClimbRise) level_ = ground;
      r_.highest_level_m = std::max(r_.highest_level_m, level_);
    }
    if (curve_)
      *curve_ << t << ',' << r_.trials << ',' << o.rho1[0] << ',' << o.rho1[1] << ',' << o.x1[0] << ',' << o.x1[1] << ','
              << o.x0[0] << ',' << o.x0[1] << ',' << o.bj << ',' << s.us[0] << ',' << s.us[1] << ',' << progress << ','
              << p.y - start_.y << ',' << p.yaw << ',' << event << '\n';

    r_.time_s = t;
    if (on_period_) {
      r_.rho1 = rho;
      on_period_(r_, lastChange_);
    }
    if (t - lastChange_ >= convergence_ && (!spec_.autonomous || climbsSinceChange_ > 0)) {
      r_.converged = true;
      r_.convergence_time_s = t;
      r_.rho1_last_change_s = lastChange_;
      return {"converged", "rho1 unchanged for " + amos::shortNumber(convergence_) + " s"};
    }
    if (t >= spec_.max_time_s)
      return {"budget", "time budget of " + amos::shortNumber(spec_.max_time_s) + " s used up before convergence"};
    // Reset mode: every event puts the robot back. Autonomous: only a fall does.
    if (*event && (!spec_.autonomous || std::string(event) == "fell")) {
      offset_ += robot.time();
      arena_.restart();
      // The original harness clears the learning signals when it puts the robot back: the
      // next approach does not replay this one's lean from the delay line.
      if (c_.config().harness == control::Harness::Original) c_.resetSignals();
      start_ = robot.trunkPose();
      level_ = groundUnderTrunk(start_);
      episodeStart_ = offset_;
      ++r_.trials;
    }
    return {};
  }

  Verdict failed(const RobotIO&, const std::exception& e) override {
    if (!dynamic_cast<const model::Diverged*>(&e)) throw;
    return {"diverged", std::string("simulation diverged: ") + e.what()};
  }

 private:
  // Autonomous mode counts a climb whenever the ground under the whole trunk (its centre
  // and its rear end) rises to a higher level: arena terraces; walking back down and up
  // again counts again, a front that gets up and slides back does not. It converges only
  // when the robot climbed at least once while rho1 stayed unchanged.
  static constexpr double kClimbRise = 0.005;  // [m], below the arena's smallest step (1 cm)
  double groundUnderTrunk(const TrunkPose& q) const {
    return std::min(arena_.groundAt(q.x, q.y),
                    arena_.groundAt(q.x - rearHalf_ * std::cos(q.yaw), q.y - rearHalf_ * std::sin(q.yaw)));
  }

  const LearnSpec& spec_;
  double convergence_, rearHalf_;
  control::Controller& c_;
  Arena& arena_;
  std::ostream* curve_;
  const LearnProgressFn& on_period_;
  LearnResult& r_;
  double offset_ = 0;  // simulated time of the previous episodes (the robot's clock restarts)
  double lastChange_ = 0;
  double rhoBefore_ = 0;
  bool armed_ = true;  // a reflex counts once x0 has decayed since the last one
  TrunkPose start_{};
  double episodeStart_ = 0;
  double level_ = 0;
  int climbsSinceChange_ = 0;
};

}  // namespace

LearnResult runLearning(const model::Description& desc, const LearnSpec& spec, const LearnProgressFn& on_period) {
  control::ControllerConfig cfg = spec.cfg;
  cfg.ico.learning = true;
  cfg.avoidance.enabled = spec.autonomous;
  control::drawStartPhase(cfg, spec.sim.seed);
  NeuralController controller(cfg);
  model::SimRobot robot(desc, spec.sim);
  SimArena arena(robot);

  std::optional<records::PartFile> curve;
  if (!spec.curve_path.empty()) {
    curve.emplace(spec.curve_path);
    curve->out() << std::setprecision(9)
                 << "time_s,trial,rho1_right,rho1_left,x1_right,x1_left,x0_right,x0_left,bj_output,us_right,us_left,"
                    "trunk_x_m,trunk_y_m,yaw_rad,event\n";
  }
  LearnResult r;
  LearningJudge judge(spec, cfg.convergence_time_s, desc.trunk.length, controller.controller(), arena,
                      curve ? &curve->out() : nullptr, on_period, r);
  const LoopEnd end = runLoop(robot, &controller, {}, judge);
  r.reason = end.verdict.reason;
  const control::Controller& c = controller.controller();
  r.turns = c.state().avoid.turns;
  r.rho1_right = c.outputs().rho1[0];
  r.rho1_left = c.outputs().rho1[1];
  r.rho1 = 0.5 * (r.rho1_right + r.rho1_left);
  if (curve) curve->commit();
  return r;
}

}  // namespace amos::sim
