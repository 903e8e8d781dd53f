// records::aggregateLearning over a mix of converged, not-converged and diverged runs,
// against hand-computed values.
#include <gtest/gtest.h>

#include <cmath>

#include "records/LearnAggregate.h"

using amos::records::aggregateLearning;
using amos::records::LearnRecord;
using nlohmann::json;

namespace {
LearnRecord run(const char* outcome, double rho1, double t = NAN) {
  LearnRecord r;
  r.outcome = outcome;
  r.converged = std::string(outcome) == "converged";
  r.rho1 = rho1;
  r.convergence_time_s = t;
  return r;
}
}  // namespace

// 2 converged (0.2 at 100 s, 0.4 at 300 s), 1 not converged (0.9), 1 diverged (5.0):
// basis converged, mean 0.3, SD sqrt(0.02); times 200 +- sqrt(20000); n 4, 2 converged, 1 diverged.
TEST(LearnAggregate, MeanOverTheConvergedRunsDivergedCountedApart) {
  const auto c = aggregateLearning({run("converged", 0.2, 100), run("not-converged", 0.9), run("diverged", 5.0),
                                    run("converged", 0.4, 300)});
  EXPECT_EQ(c.n, 4);
  EXPECT_EQ(c.n_converged, 2);
  EXPECT_EQ(c.n_diverged, 1);
  EXPECT_EQ(c.basis, "converged");
  EXPECT_EQ(c.rho1.n, 2);
  EXPECT_NEAR(c.rho1.mean, 0.3, 1e-15);
  EXPECT_NEAR(c.rho1.sd, std::sqrt(0.02), 1e-15);
  EXPECT_EQ(c.convergence_time_s.n, 2);
  EXPECT_DOUBLE_EQ(c.convergence_time_s.mean, 200);
  EXPECT_NEAR(c.convergence_time_s.sd, std::sqrt(20000.0), 1e-9);
  EXPECT_DOUBLE_EQ(c.convergedFraction(), 0.5);
}

// None converged: over every run that did not diverge (0.5, 0.7), the diverged 9.0 left out.
TEST(LearnAggregate, NoneConvergedMeansAllRunsThatDidNotDiverge) {
  const auto c = aggregateLearning({run("not-converged", 0.5), run("diverged", 9.0), run("not-converged", 0.7)});
  EXPECT_EQ(c.basis, "all");
  EXPECT_EQ(c.n, 3);
  EXPECT_EQ(c.n_converged, 0);
  EXPECT_EQ(c.n_diverged, 1);
  EXPECT_EQ(c.rho1.n, 2);
  EXPECT_NEAR(c.rho1.mean, 0.6, 1e-15);
  EXPECT_NEAR(c.rho1.sd, std::sqrt(0.02), 1e-15);
  EXPECT_EQ(c.convergence_time_s.n, 0);
  EXPECT_TRUE(std::isnan(c.convergence_time_s.mean));
  EXPECT_DOUBLE_EQ(c.convergedFraction(), 0.0);
}

// One run: its value, an undefined SD (never 0).
TEST(LearnAggregate, OneRunHasNoSd) {
  const auto c = aggregateLearning({run("not-converged", 0.0)});
  EXPECT_EQ(c.basis, "all");
  EXPECT_DOUBLE_EQ(c.rho1.mean, 0.0);
  EXPECT_TRUE(std::isnan(c.rho1.sd));
}

TEST(LearnAggregate, EveryRunDivergedHasNoMean) {
  const auto c = aggregateLearning({run("diverged", 1.0), run("diverged", 2.0)});
  EXPECT_EQ(c.n, 2);
  EXPECT_EQ(c.n_diverged, 2);
  EXPECT_TRUE(std::isnan(c.rho1.mean));
  EXPECT_EQ(c.rho1.n, 0);
}

// A converged run without a finite rho1 counts as converged but not in the mean.
TEST(LearnAggregate, RunsWithoutRho1AreNotInTheMean) {
  const auto c = aggregateLearning({run("converged", NAN, 50), run("converged", 0.3, 70)});
  EXPECT_EQ(c.n_converged, 2);
  EXPECT_EQ(c.rho1.n, 1);
  EXPECT_DOUBLE_EQ(c.rho1.mean, 0.3);
  EXPECT_EQ(c.convergence_time_s.n, 2);
}

// The typed reader of a learning record: tolerant of absent and mistyped fields; the
// "converged" flag alone (records of other writers) counts, a diverged run never converged.
TEST(LearnAggregate, LearnRecordFromRecord) {
  const LearnRecord a = LearnRecord::fromJson(json{{"outcome", "converged"}, {"converged", true}, {"rho1", 0.31},
                                               {"convergence_time_s", 1712.5}, {"rho1_last_change_s", 812.5}});
  EXPECT_TRUE(a.hasConverged());
  EXPECT_DOUBLE_EQ(a.rho1, 0.31);
  EXPECT_DOUBLE_EQ(a.convergence_time_s, 1712.5);
  EXPECT_DOUBLE_EQ(a.rho1_last_change_s, 812.5);
  const LearnRecord b = LearnRecord::fromJson(json{{"converged", true}, {"rho1", "x"}, {"convergence_time_s", nullptr}});
  EXPECT_TRUE(b.hasConverged());
  EXPECT_TRUE(std::isnan(b.rho1));
  EXPECT_TRUE(std::isnan(b.convergence_time_s));
  const LearnRecord d = LearnRecord::fromJson(json{{"outcome", "diverged"}, {"converged", true}});
  EXPECT_TRUE(d.diverged());
  EXPECT_FALSE(d.hasConverged());
  EXPECT_FALSE(LearnRecord::fromJson(json::array()).hasConverged());
}

// Records before issue 29 wrote rho1's last change as convergence_time_s and had no
// rho1_last_change_s: read, the last change is that, and the declared convergence their time_s
// (the run stopped when it declared convergence); without a time_s it is not known.
TEST(LearnRecord, TheOldSpellingOfTheConvergenceTimeIsReadAsTheLastChange) {
  const LearnRecord old = LearnRecord::fromJson(
      json{{"outcome", "converged"}, {"converged", true}, {"convergence_time_s", 2483.0}, {"time_s", 3383.1}});
  EXPECT_DOUBLE_EQ(old.rho1_last_change_s, 2483.0);
  EXPECT_DOUBLE_EQ(old.convergence_time_s, 3383.1);
  const LearnRecord noTime = LearnRecord::fromJson(json{{"outcome", "converged"}, {"convergence_time_s", 2483.0}});
  EXPECT_DOUBLE_EQ(noTime.rho1_last_change_s, 2483.0);
  EXPECT_TRUE(std::isnan(noTime.convergence_time_s));
  const LearnRecord never = LearnRecord::fromJson(json{{"outcome", "not-converged"}, {"convergence_time_s", nullptr}, {"time_s", 14400.0}});
  EXPECT_TRUE(std::isnan(never.convergence_time_s));
  EXPECT_TRUE(std::isnan(never.rho1_last_change_s));
}

// The learning record's one to/from JSON: what the writer sets reads back the same, a NaN
// convergence time is null on disk.
TEST(LearnRecord, WriteThenRead) {
  LearnRecord l;
  l.outcome = "converged";
  l.reason = "rho1 unchanged for 900 s";
  l.rho1 = 0.27, l.rho1_right = 0.26, l.rho1_left = 0.28;
  l.converged = true;
  l.convergence_time_s = 2134.5;
  l.rho1_last_change_s = 1234.5;
  l.time_s = 2134.5;
  l.trials = 40, l.reflexes = 12, l.successes = 28, l.climbs = 0, l.turns = 1, l.falls = 2, l.lane_exits = 3, l.timeouts = 4;
  json rec = {{"key", "k"}, {"params", {{"c", 0.03}}}};
  l.writeTo(rec);
  EXPECT_EQ(rec["key"], "k");
  EXPECT_EQ(rec["trials"].dump(), "40");  // integers stay integers in records.jsonl
  const LearnRecord b = LearnRecord::fromJson(json::parse(rec.dump()));
  EXPECT_EQ(b.outcome, l.outcome);
  EXPECT_EQ(b.reason, l.reason);
  EXPECT_DOUBLE_EQ(b.rho1_left, 0.28);
  EXPECT_DOUBLE_EQ(b.convergence_time_s, 2134.5);
  EXPECT_DOUBLE_EQ(b.rho1_last_change_s, 1234.5);
  EXPECT_EQ(b.lane_exits, 3);
  EXPECT_EQ(b.timeouts, 4);
  l.converged = false;
  l.convergence_time_s = NAN;
  l.rho1_last_change_s = NAN;
  l.writeTo(rec);
  EXPECT_TRUE(rec["convergence_time_s"].is_null());
  EXPECT_TRUE(rec["rho1_last_change_s"].is_null());
}
