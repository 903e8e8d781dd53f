// Issue 29: a learning episode after a reset starts like a trial of the original harness. The
// original clears the learning signals when it puts the robot back (resetSignals()), so the
// next approach starts with x0 = x1 = 0 and an empty delay line; amos before issue 29 put
// back only the mechanics, and the delay line replayed the last approach's lean.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "Harness.h"
#include "sim/Learning.h"

using namespace amos;

namespace {

struct Row {
  int trial = 0;
  double x1r = 0, x1l = 0, x0r = 0, x0l = 0, bj = 0;
  std::string event;
};

std::vector<Row> readCurve(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (f.size() < 14) continue;
    Row r;
    r.trial = std::stoi(f[1]);
    r.x1r = std::stod(f[4]), r.x1l = std::stod(f[5]), r.x0r = std::stod(f[6]), r.x0l = std::stod(f[7]);
    r.bj = std::stod(f[8]);
    r.event = f.size() > 14 ? f[14] : "";
    rows.push_back(r);
  }
  return rows;
}

// The rows of a short learning run at 12 cm up to its first reflex and the 100 periods after;
// it starts from rho1 = 0.05 (too little for 12 cm), so the approach leans before the reflex.
std::vector<Row> firstReset(control::Harness h, std::size_t& reflexRow) {
  sim::LearnSpec spec;
  spec.cfg = test::neuralConfig(0.03, 0.05);
  spec.cfg.ico.learning = true;
  spec.cfg.ico.mu = 0.01;
  spec.cfg.harness = h;
  spec.sim.obstacle = "step:h=0.12,d=0.75";
  spec.sim.noise = 0.02;
  spec.sim.control_period_s = spec.cfg.control_period_s;
  spec.max_time_s = 120;
  spec.curve_path = (std::filesystem::temp_directory_path() /
                     ("amos_episode_start_" + std::string(control::harnessName(h)) + ".csv")).string();
  const sim::LearnResult r = sim::runLearning(test::description(), spec);
  EXPECT_GE(r.reflexes, 1) << "no reflex within the budget: " << r.reason;
  const std::vector<Row> rows = readCurve(spec.curve_path);
  std::filesystem::remove(spec.curve_path);
  reflexRow = rows.size();
  for (std::size_t i = 0, seen = 0; i < rows.size(); ++i)
    if (rows[i].event == "reflex" && ++seen == 1) {
      reflexRow = i;
      break;
    }
  EXPECT_LT(reflexRow + 101, rows.size()) << "the run ended too soon after its first reflex";
  return rows;
}

double maxAbsBj(const std::vector<Row>& rows, std::size_t from, std::size_t n) {
  double m = 0;
  for (std::size_t i = from; i < from + n && i < rows.size(); ++i) m = std::max(m, std::abs(rows[i].bj));
  return m;
}

}  // namespace

TEST(EpisodeStart, TheOriginalHarnessClearsTheLearningSignalsAtAReset) {
  std::size_t k = 0, f = 0;
  const std::vector<Row> rows = firstReset(control::Harness::Original, k);
  const std::vector<Row> fresh = firstReset(control::Harness::Fresh, f);
  ASSERT_LT(k + 101, rows.size());
  ASSERT_LT(f + 101, fresh.size());
  const Row& at = rows[k];
  const Row& next = rows[k + 1];
  EXPECT_EQ(next.trial, at.trial + 1);
  EXPECT_GT(std::max(at.x1r, at.x1l), 0.5) << "x1 at the obstacle";
  // One step after the reset: x1 restarts from 0 (one low-pass step of the kept activity).
  EXPECT_LT(std::max(next.x1r, next.x1l), 0.15);
  EXPECT_EQ(next.x0r, 0.0);
  EXPECT_EQ(next.x0l, 0.0);
  // Before issue 29 (fresh) the signals ran on across the reset ...
  EXPECT_GT(std::max(fresh[f + 1].x1r, fresh[f + 1].x1l), 0.5);
  // ... and the next approach replayed the last one's lean from the 100-step delay line.
  const double replayed = maxAbsBj(fresh, f + 3, 98), now = maxAbsBj(rows, k + 3, 98);  // the BJC network settles in two steps
  EXPECT_LT(now, 0.1 * replayed) << "BJ after the reset: original " << now << ", fresh " << replayed;
}
