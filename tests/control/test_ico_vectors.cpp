// Reproduces ico_mu0.01.csv / ico_mu0.1.csv: the ICO learning circuit (both US sides)
// over five open-loop episodes without reset, run through the full controller.
#include <gtest/gtest.h>

#include "Harness.h"
#include "VectorData.h"

using namespace amos::control;
using namespace amos::control::test;

namespace {

// Episode of 800 steps: 200 x 0, ramp (j-199)/300 up to 1.0, 100 x 1.0, 200 x 0.
double episodeUs(long row) {
  const long j = row % 800;
  if (j < 200 || j >= 600) return 0.0;
  if (j < 500) return (j - 199) / 300.0;
  return 1.0;
}

void runIco(const std::string& mu, const std::vector<double>& rho1PerEpisode) {
  const Table t = loadTable("ico_mu" + mu + ".csv");
  ControllerConfig cfg = ControllerConfig::original();
  cfg.ico.learning = true;
  cfg.ico.mu = std::stod(mu);
  ControllerState s = makeState(cfg);
  OriginalSensors in = flatGround();
  Deviation x1, x0, d, rho, learner, prolong, bjc, rhoL, bjcL;
  size_t next = 0;
  std::vector<double> endRho;
  for (long k = 0; k < 4000; ++k) {
    in.us = {episodeUs(k), episodeUs(k)};
    stepOriginal(cfg, s, in);
    const IcoLearner& R = s.ico[0];
    const IcoLearner& L = s.ico[1];
    if (k % 800 == 799) endRho.push_back(R.rho1);
    if (next >= t.rows.size() || t.rows[next][0] != k) continue;
    const auto& row = t.rows[next++];
    ASSERT_EQ(in.us[0], row[t.col("us_in")]) << "episode generator, row " << k;
    x1.add(R.x1, row[t.col("x1_predic_out")], k, 0.0);
    x0.add(R.x0, row[t.col("x0_reflex_out")], k, 0.0);
    d.add(R.d_reflex, row[t.col("d_reflex")], k, 0.0);
    rho.add(R.rho1, row[t.col("rho1")], k, 0.0);
    learner.add(R.learner, row[t.col("learner_out")], k, 0.0);
    prolong.add(R.prolong, row[t.col("prolong_out")], k, 0.0);
    bjc.add(R.bjc_in, row[t.col("bjc_in")], k, 0.0);
    rhoL.add(L.rho1, row[t.col("rho1_L")], k, 0.0);
    bjcL.add(L.bjc_in, row[t.col("bjc_in_L")], k, 0.0);
    EXPECT_EQ(R.reflex_latch ? 1.0 : 0.0, row[t.col("reflex_reset")]) << k;
    EXPECT_EQ(s.out.x0[0], R.x0);
    EXPECT_EQ(s.out.rho1[1], L.rho1);
  }
  EXPECT_EQ(next, t.rows.size());
  // Bit-exact: zero tolerance on every compared value.
  for (const Deviation* v : {&x1, &x0, &d, &rho, &learner, &prolong, &bjc, &rhoL, &bjcL})
    EXPECT_EQ(v->first_bad, -1) << "max deviation " << v->max;
  ASSERT_EQ(endRho.size(), 5u);
  for (int e = 0; e < 5; ++e) EXPECT_NEAR(endRho[e], rho1PerEpisode[e], 1e-11) << "episode " << e + 1;
}

}  // namespace

TEST(IcoVectors, Mu001) {
  runIco("0.01", {0.010615530526, 0.021231061052, 0.031846591578, 0.042462122104, 0.053077652630});
}

TEST(IcoVectors, Mu01) {
  runIco("0.1", {0.106155305261, 0.212310610521, 0.318465915782, 0.424621221043, 0.530776526304});
}
