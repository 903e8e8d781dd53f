// Each of the six gaits walks forward on flat ground for 60 s without falling; speed
// rises with c; the stance pattern of the wave gait differs from the tripod's.
#include <gtest/gtest.h>

#include "Harness.h"
#include "control/Cpg.h"

#include <array>
#include <vector>

using namespace amos;

namespace {

// Feet on the ground (force > 3 N) and the lift onsets of R1 and R0 (CTr command rising
// above its stance floor), to read the gait's phase relations.
class GaitRecorder : public sim::TrialObserver {
 public:
  void afterPeriod(const RobotIO& robot, const SensorFrame& s, const MotorFrame& m) override {
    if (s.time_s < 20) return;  // after the start-up of the CPG post-processing
    // The foot forces are the simulated robot's (runNeural runs one).
    for (double f : dynamic_cast<const model::SimRobot&>(robot).footForces()) feet_ += f > 3.0 ? 1 : 0;
    for (int i = 0; i < 2; ++i) {
      const bool up = m.cmd[motorIndex(JointKind::CTr, i == 0 ? R1 : R0)] > 0.65;
      if (up && !wasUp_[i]) onsets_[i].push_back(step_);
      wasUp_[i] = up;
    }
    ++step_;
  }
  double meanFeetDown() const { return feet_ / step_; }
  // Phase by which R0 (front) lifts after R1 (middle), in cycles: the wave gait's
  // metachronal lag is small (~1/5), the tripod's neighbours are in antiphase (~1/2).
  double frontLagBehindMiddle() const {
    const auto& r0 = onsets_[1];
    const auto& r1 = onsets_[0];
    if (r0.size() < 3 || r1.empty()) return -1;
    const double period = double(r0.back() - r0.front()) / (r0.size() - 1);
    double sum = 0;
    int n = 0;
    for (long t : r0) {
      long last = -1;
      for (long u : r1)
        if (u <= t) last = u;
      if (last >= 0) sum += (t - last) / period, ++n;
    }
    return n ? sum / n : -1;
  }

 private:
  double feet_ = 0;
  long step_ = 0;
  std::array<bool, 2> wasUp_{};
  std::array<std::vector<long>, 2> onsets_;
};

}  // namespace

TEST(Gaits, AllSixWalkForwardAndSpeedRisesWithC) {
  const char* gaits[] = {"wave", "tetrapod", "caterpillar", "intermixed", "slow-tripod", "fast-tripod"};
  std::vector<double> speed;
  std::vector<double> stance, lag;
  for (const char* g : gaits) {
    GaitRecorder counter;
    const sim::TrialResult r = test::runNeural(test::neuralConfig(control::gaitByName(g)), "none", 60, 0, &counter);
    EXPECT_EQ(r.outcome, "completed") << g << ": " << r.reason;
    EXPECT_GT(r.distance_m, 0.5) << g;                              // >= 0.8 cm/s
    EXPECT_LT(std::abs(r.lateral_m), 0.35 * r.distance_m) << g;
    EXPECT_LT(r.max_roll_deg, 15) << g;
    speed.push_back(r.distance_m / r.time_s);
    stance.push_back(counter.meanFeetDown());
    lag.push_back(counter.frontLagBehindMiddle());
    std::cout << g << ": " << speed.back() * 100 << " cm/s, lateral " << r.lateral_m << " m, " << stance.back()
              << " feet down on average, R0 lifts " << lag.back() << " cycles after R1\n";
  }
  for (size_t i = 1; i < speed.size(); ++i) EXPECT_GT(speed[i], speed[i - 1]) << gaits[i];
  EXPECT_GT(speed.back(), 1.6 * speed.front());
  // Wave: a metachronal wave from hind to front, neighbours ~1/5 cycle apart; fast tripod:
  // ipsilateral neighbours in antiphase (R0, L1, R2 against L0, R1, L2).
  EXPECT_NEAR(lag.front(), 0.2, 0.08);
  EXPECT_NEAR(lag.back(), 0.5, 0.1);
  for (double feet : stance) EXPECT_GT(feet, 3.0);  // statically stable: most feet down
}
