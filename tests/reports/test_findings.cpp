// The findings' verdicts (reports/Findings.h), in-process on records made here: each rule
// agrees or departs as its records say, says "not run" without them, and the shipped claims
// file names only rules this amos knows.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "reports/Findings.h"

using nlohmann::json;
using namespace amos::reports;

namespace {

Record trial(const std::string& experiment, double h, const std::string& gait, const std::string& config,
             const std::string& outcome, double omega = 1, double energy = 0) {
  Record r;
  r.experiment = experiment, r.kind = "trial", r.outcome = outcome;
  r.key = experiment + std::to_string(h) + gait + config + std::to_string(omega) + std::to_string(energy);
  r.j = {{"experiment", experiment}, {"kind", "trial"}, {"outcome", outcome},
         {"params", {{"h_m", h}, {"gait", gait}, {"config", config}, {"omega", omega}, {"obstacle", "carpet:h=0.11"}}}};
  if (energy > 0) r.j["energy_ws"] = energy, r.j["specific_resistance"] = energy / 56.9;
  return r;
}

// Heatmap cells of `ok` successes in `n` trials.
void cell(ResultsDir& d, double h, const std::string& gait, const std::string& config, int ok, int n) {
  for (int i = 0; i < n; ++i) {
    Record r = trial("heatmap", h, gait, config, i < ok ? "success" : "reflex");
    r.key += std::to_string(i);
    d.records.push_back(r);
  }
}

Finding judge(const json& rule, const Inputs& in) { return judgeClaim({{"id", "t"}, {"section", "s"}, {"rule", rule}}, in); }

}  // namespace

TEST(Findings, HighestClimbedAgreesAboveHalfAndDepartsAtHalf) {
  const json rule = {{"kind", "highest_climbed"}, {"config", "learned"}, {"gait", "wave"}, {"min_h_m", 0.15}};
  Inputs in;
  in.results.emplace_back();
  cell(in.results[0], 0.14, "wave", "learned", 19, 20);
  cell(in.results[0], 0.15, "wave", "learned", 12, 20);
  EXPECT_EQ(judge(rule, in).verdict, kAgrees);
  const std::string model = judge(rule, in).model;
  EXPECT_NE(model.find("up to 15 cm with a success rate above 0.5 (12 of 20 trials)"), std::string::npos) << model;
  in.results[0].records.clear();
  cell(in.results[0], 0.14, "wave", "learned", 19, 20);
  cell(in.results[0], 0.15, "wave", "learned", 10, 20);  // 0.5 is not above 0.5
  EXPECT_EQ(judge(rule, in).verdict, kDeparts);
}

TEST(Findings, ClimbsHigherNeedsEveryGait) {
  const json rule = {{"kind", "climbs_higher"}, {"config", "learned"}, {"than", "off"}};
  Inputs in;
  in.results.emplace_back();
  for (const char* g : {"wave", "tetrapod"}) {
    cell(in.results[0], 0.04, g, "learned", 20, 20);
    cell(in.results[0], 0.08, g, "learned", 20, 20);
    cell(in.results[0], 0.04, g, "off", 20, 20);
    cell(in.results[0], 0.08, g, "off", std::string(g) == "wave" ? 0 : 20, 20);
  }
  const Finding f = judge(rule, in);
  EXPECT_EQ(f.verdict, kDeparts) << f.model;  // tetrapod climbs 8 cm either way
  EXPECT_NE(f.model.find("higher for 1 of 2 gaits"), std::string::npos) << f.model;
}

TEST(Findings, EnergyRulesUseWelch) {
  Inputs in;
  in.results.emplace_back();
  const double a[] = {2470, 2480, 2490, 2475}, b[] = {2150, 2160, 2155, 2165}, c[] = {2152, 2158, 2161, 2149};
  for (int i = 0; i < 4; ++i) {
    in.results[0].records.push_back(trial("energy", 0.11, "wave", "omega", "success", 0.1, a[i]));
    in.results[0].records.push_back(trial("energy", 0.11, "wave", "omega", "success", 1, b[i]));
    in.results[0].records.push_back(trial("energy", 0.11, "wave", "omega", "success", 10, c[i]));
  }
  EXPECT_EQ(judge({{"kind", "energy_less"}, {"omega", 1}, {"than", 0.1}}, in).verdict, kAgrees);
  EXPECT_EQ(judge({{"kind", "energy_alike"}, {"omega", 10}, {"than", 1}}, in).verdict, kAgrees);
  EXPECT_EQ(judge({{"kind", "energy_alike"}, {"omega", 0.1}, {"than", 1}}, in).verdict, kDeparts);
  // One trial a side (a quick run): no test, so no verdict either way.
  Inputs one;
  one.results.emplace_back();
  one.results[0].records.push_back(trial("energy", 0.11, "wave", "omega", "success", 1, b[0]));
  one.results[0].records.push_back(trial("energy", 0.11, "wave", "omega", "success", 10, a[0]));
  EXPECT_EQ(judge({{"kind", "energy_alike"}, {"omega", 10}, {"than", 1}}, one).verdict, kTooFew);
}

TEST(Findings, WithoutRecordsNotRunAndUnknownKindThrows) {
  const Inputs none;
  const Finding f = judge({{"kind", "transfer_succeeds"}}, none);
  EXPECT_EQ(f.verdict, kNotRun);
  EXPECT_EQ(f.n, "–");
  EXPECT_THROW(judge({{"kind", "no_such_rule"}}, none), std::runtime_error);
}

TEST(Findings, ShippedClaimsAllKnownAndRendered) {
  const json claims = loadStudyClaims();
  const std::vector<Finding> f = judgeClaims(claims, Inputs{});  // throws on an unknown kind
  ASSERT_EQ(f.size(), claims["claims"].size());
  for (const Finding& x : f) {
    EXPECT_EQ(x.verdict, kNotRun) << x.id;
    EXPECT_FALSE(x.claim.empty()) << x.id;
  }
  const std::string md = findingsMd(f, "index.html");
  EXPECT_NE(md.find("## What the study found, and what the model shows"), std::string::npos);
  EXPECT_NE(md.find("0 agree, 0 depart, " + std::to_string(f.size()) + " not run"), std::string::npos) << md;
  EXPECT_NE(findingsHtml(f).find("id=\"findings\""), std::string::npos);
}

// Coincide: the first height a gait does not learn is the heatmap's next height above the highest
// it climbs.
TEST(Findings, LimitsCoincideOnTheHeatmapsGrid) {
  auto learn = [](double h, const std::string& outcome) {
    Record r;
    r.experiment = "weights", r.kind = "learn", r.outcome = outcome;
    r.key = "h=" + std::to_string(h);
    r.j = {{"experiment", "weights"}, {"kind", "learn"}, {"outcome", outcome}, {"rho1", 1.0},
           {"converged", outcome == "converged"}, {"convergence_time_s", 1000.0}, {"rho1_last_change_s", 100.0},
           {"params", {{"h_m", h}, {"gait", "fast-tripod"}}}};
    return r;
  };
  const json rule = {{"kind", "limits_coincide"}, {"tolerance_cm", 1}};
  for (const double unlearned : {0.08, 0.14}) {
    Inputs in;
    in.results.emplace_back();
    for (double h : {0.02, 0.08, 0.14}) in.results[0].records.push_back(learn(h, h >= unlearned ? "not-converged" : "converged"));
    cell(in.results[0], 0.02, "fast-tripod", "learned", 4, 4);
    cell(in.results[0], 0.08, "fast-tripod", "learned", 4, 4);
    cell(in.results[0], 0.14, "fast-tripod", "learned", 0, 4);
    const Finding f = judge(rule, in);
    EXPECT_EQ(f.verdict, unlearned == 0.14 ? kAgrees : kDeparts) << f.model;
    EXPECT_NE(f.model.find("climbed up to 8 cm"), std::string::npos) << f.model;
  }
}
