#include <unistd.h>

#include <cstdio>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "energetics/Replay.h"

using namespace amos;
using namespace amos::energetics;

namespace {

ElectricalParams params() { return loadElectricalParams(AMOS_ENERGETICS_PARAMS_FILE); }

RecordedTrajectory sineTrajectory(const ElectricalParams& p, int n, double dt) {
  RecordedTrajectory tr;
  for (int k = 0; k < n; ++k) {
    tr.time_s.push_back(k * dt);
    MotorRow d{}, w{}, tq{};
    for (int m = 0; m < kMotors; ++m) {
      d[m] = 0.4 * std::sin(0.2 * k + 0.3 * m);
      w[m] = 0.8 * std::cos(0.2 * k + 0.3 * m);
      const ServoElectricalModel s(p.servoFor(m), 0.0);
      tq[m] = s.lineTorque(d[m], w[m]);
    }
    tr.duty.push_back(d);
    tr.omega_rad_s.push_back(w);
    tr.torque_nm.push_back(tq);
  }
  return tr;
}

}  // namespace

TEST(Replay, DutyAndTorqueSourcesAgree) {
  const ElectricalParams p = params();
  RecordedTrajectory tr = sineTrajectory(p, 100, 1.0 / 27.0);
  const ReplayResult a = replay(p, tr);
  EXPECT_EQ(a.source_used, ReplaySource::DutyOmega);
  ReplayOptions o;
  o.source = ReplaySource::TorqueOmega;
  const ReplayResult b = replay(p, tr, o);
  ASSERT_EQ(a.steps.size(), 100u);
  ASSERT_EQ(b.steps.size(), 100u);
  for (std::size_t k = 0; k < a.steps.size(); ++k) {
    EXPECT_NEAR(a.steps[k].bus_current_a, b.steps[k].bus_current_a, 1e-6) << k;
    EXPECT_LT(a.steps[k].max_line_residual_nm, 1e-9);
  }
  EXPECT_NEAR(a.energy.summary(56.9, 1.0).energy_ws, b.energy.summary(56.9, 1.0).energy_ws, 1e-6);
}

TEST(Replay, MatchesItsOwnLogAndComparesWithMeasured) {
  const ElectricalParams p = params();
  RecordedTrajectory tr = sineTrajectory(p, 60, 1.0 / 27.0);
  const ReplayResult first = replay(p, tr);
  for (const StepRecord& r : first.steps) tr.measured_current_a.push_back(r.bus_current_a + 0.1);
  const ReplayResult second = replay(p, tr);
  EXPECT_NEAR(second.rms_error_a, 0.1, 1e-9);
  EXPECT_NEAR(second.measured_mean_a - second.predicted_mean_a, 0.1, 1e-9);
}

TEST(Replay, CommandPositionDifferentiatesAngles) {
  ElectricalParams p = params();
  RecordedTrajectory tr;
  const double dt = 1.0 / 27.0;
  const auto ranges = defaultJointRanges();
  // TR0 ramps at 0.5 rad/s and its command leads it by 0.05 rad; all others hold at the
  // middle of their range with the command on target.
  for (int k = 0; k < 30; ++k) {
    tr.time_s.push_back(k * dt);
    MotorRow q{}, c{};
    for (int m = 0; m < kMotors; ++m) q[m] = 0.5 * (ranges[m].lo_rad + ranges[m].hi_rad);
    q[0] = 0.5 * k * dt;
    const double target = q[0] + 0.5 * 0.5 * dt + 0.05;  // mid-period angle + 0.05
    c[0] = 2.0 * (target - ranges[0].lo_rad) / (ranges[0].hi_rad - ranges[0].lo_rad) - 1.0;
    tr.joint_rad.push_back(q);
    tr.command.push_back(c);
  }
  const ReplayResult r = replay(p, tr);
  EXPECT_EQ(r.source_used, ReplaySource::CommandPosition);
  const ServoElectricalModel s(p.legServo(), p.quiescent_current_a);
  const double duty = p.position_loop.gain_per_rad * 0.05;
  const double idle_bus = (kMotors - 1) * p.quiescent_current_a;
  // After the first period's transient, TR0 sits at its steady state.
  for (std::size_t k = 2; k < r.steps.size(); ++k)
    EXPECT_NEAR(r.steps[k].bus_current_a, idle_bus + s.steadySupplyCurrent(duty, 0.5), 1e-3) << k;
}

TEST(Replay, RejectsBadTrajectories) {
  const ElectricalParams p = params();
  RecordedTrajectory tr = sineTrajectory(p, 5, 0.1);
  tr.time_s[3] = tr.time_s[2];
  EXPECT_THROW(replay(p, tr), std::runtime_error);
  tr = sineTrajectory(p, 5, 0.1);
  tr.omega_rad_s.pop_back();
  EXPECT_THROW(replay(p, tr), std::runtime_error);
  RecordedTrajectory empty;
  EXPECT_THROW(replay(p, empty), std::runtime_error);
}

TEST(Replay, ReadsCsvWithAdcCurrent) {
  const ElectricalParams p = params();
  const std::string path = ::testing::TempDir() + "energetics_traj.csv";
  {
    std::ofstream out(path);
    out << "t_s";
    for (int m = 0; m < kMotors; ++m) out << ",duty_" << motorName(m);
    for (int m = 0; m < kMotors; ++m) out << ",omega_" << motorName(m);
    out << ",current_adc\n";
    for (int k = 0; k < 4; ++k) {
      out << k * 0.04;
      for (int m = 0; m < kMotors; ++m) out << "," << (m == 0 ? 1.0 : 0.0);
      for (int m = 0; m < kMotors; ++m) out << ",0";
      out << "," << 140 << "\n";
    }
  }
  const RecordedTrajectory tr = readTrajectoryCsv(path, p);
  ASSERT_EQ(tr.time_s.size(), 4u);
  ASSERT_EQ(tr.duty.size(), 4u);
  EXPECT_TRUE(tr.torque_nm.empty());
  EXPECT_DOUBLE_EQ(tr.duty[2][0], 1.0);
  EXPECT_NEAR(tr.measured_current_a[0], (140 * 5.0 / 256 - 2.5) / 0.037, 1e-12);
  const ReplayResult r = replay(p, tr);
  EXPECT_GT(r.steps.back().bus_current_a, 5.0);  // TR0 stalled at full duty: ~6 A

  {
    std::ofstream out(path);
    out << "t_s,duty_TR0\n0,1\n";
  }
  try {
    readTrajectoryCsv(path, p);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("duty_"), std::string::npos) << e.what();
  }
}

// docs/reliability.md, issue 16: a cut last line is skipped, not an error; a file over the
// limit is refused naming it, before anything is read.
TEST(Replay, SkipsPartialLastLineAndRefusesHugeFiles) {
  const ElectricalParams p = params();
  const std::string path = ::testing::TempDir() + "energetics_traj_partial.csv";
  {
    std::ofstream out(path);
    out << "t_s";
    for (int m = 0; m < kMotors; ++m) out << ",duty_" << motorName(m);
    out << "\n0";
    for (int m = 0; m < kMotors; ++m) out << ",0.5";
    out << "\n0.04,0.5,0.";  // cut while writing
  }
  const RecordedTrajectory tr = readTrajectoryCsv(path, p);
  EXPECT_EQ(tr.time_s.size(), 1u);
  EXPECT_EQ(tr.partial_bytes, 11);
  ASSERT_EQ(::truncate(path.c_str(), 2ll * 1024 * 1024 * 1024), 0);  // sparse 2 GiB
  try {
    readTrajectoryCsv(path, p);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": too large (more than 1 GiB"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}
