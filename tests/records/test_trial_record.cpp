// records::TrialRecord: every field written and read back, absent stays absent and null stays
// null, the old spellings read, mistyped fields tolerated and kept, unknown fields kept.
#include <gtest/gtest.h>

#include <cmath>

#include "records/TrialRecord.h"

using namespace amos::records;
using nlohmann::json;

namespace {

TrialRecord full() {
  TrialRecord t;
  t.outcome = "success";
  t.reason = "the trunk passed the goal distance";
  t.time_s = 7.5;
  t.distance_m = 1.02;
  t.lateral_m = -0.01;
  t.speed_m_s = 0.136;
  t.max_pitch_deg = 12.5;
  t.max_roll_deg = 3.25;
  t.control_steps = 75;
  t.reflex_periods = 4;
  t.max_bj_deg = 20.5;
  t.energy_ws = 385.5;
  t.mean_current_a = 9.5;
  t.mean_power_w = 48.25;
  t.specific_resistance = 171.0;
  t.energy_by_group_ws = std::map<std::string, double>{{"BJ", 8.5}, {"CTr", 181.5}, {"FTi", 99.0}, {"TC", 96.5}};
  t.energy_by_leg_ws = std::map<std::string, double>{{"BJ", 8.5}, {"L0", 39.5}, {"R0", 77.25}};
  t.link = json{{"cycles", 100}, {"valid", 98}, {"skipped", 2}};
  return t;
}

}  // namespace

TEST(TrialRecord, EveryFieldWrittenUnderItsKeyAndReadBack) {
  const json j = full().toJson();
  EXPECT_EQ(j.dump(),
            "{\"control_steps\":75,\"distance_m\":1.02,\"energy_by_group_ws\":{\"BJ\":8.5,\"CTr\":181.5,\"FTi\":99.0,"
            "\"TC\":96.5},\"energy_by_leg_ws\":{\"BJ\":8.5,\"L0\":39.5,\"R0\":77.25},\"energy_ws\":385.5,\"lateral_m\":-0.01,"
            "\"link\":{\"cycles\":100,\"skipped\":2,\"valid\":98},\"max_bj_deg\":20.5,\"max_pitch_deg\":12.5,"
            "\"max_roll_deg\":3.25,\"mean_current_a\":9.5,\"mean_power_w\":48.25,\"outcome\":\"success\",\"reason\":\"the "
            "trunk passed the goal distance\",\"reflex_periods\":4,\"specific_resistance\":171.0,\"speed_m_s\":0.136,"
            "\"time_s\":7.5}");
  const TrialRecord t = TrialRecord::fromJson(j);
  const TrialRecord f = full();
  EXPECT_EQ(t.outcome, f.outcome);
  EXPECT_EQ(t.reason, f.reason);
  EXPECT_EQ(t.time_s, f.time_s);
  EXPECT_EQ(t.distance_m, f.distance_m);
  EXPECT_EQ(t.lateral_m, f.lateral_m);
  EXPECT_EQ(t.speed_m_s, f.speed_m_s);
  EXPECT_EQ(t.max_pitch_deg, f.max_pitch_deg);
  EXPECT_EQ(t.max_roll_deg, f.max_roll_deg);
  EXPECT_EQ(t.control_steps, f.control_steps);
  EXPECT_EQ(t.reflex_periods, f.reflex_periods);
  EXPECT_EQ(t.max_bj_deg, f.max_bj_deg);
  EXPECT_EQ(t.energy_ws, f.energy_ws);
  EXPECT_EQ(t.mean_current_a, f.mean_current_a);
  EXPECT_EQ(t.mean_power_w, f.mean_power_w);
  EXPECT_EQ(t.specific_resistance, f.specific_resistance);
  EXPECT_EQ(t.energy_by_group_ws, f.energy_by_group_ws);
  EXPECT_EQ(t.energy_by_leg_ws, f.energy_by_leg_ws);
  EXPECT_EQ(t.link, f.link);
  EXPECT_TRUE(t.other.empty());
  EXPECT_TRUE(t.succeeded());
  EXPECT_EQ(t.toJson(), j);
}

TEST(TrialRecord, CountsStayWholeNumbers) {
  EXPECT_EQ(full().toJson()["control_steps"].dump(), "75");  // not 75.0
  EXPECT_TRUE(full().toJson()["control_steps"].is_number_integer());
  EXPECT_EQ(TrialRecord::fromJson(json{{"reflex_periods", 3.0}}).reflex_periods, 3L);
}

TEST(TrialRecord, AbsentStaysAbsentAndNullStaysNull) {
  const TrialRecord none = TrialRecord::fromJson(json::object());
  EXPECT_FALSE(none.outcome || none.time_s || none.control_steps || none.energy_ws || none.energy_by_group_ws || none.link);
  EXPECT_FALSE(none.succeeded());
  EXPECT_EQ(none.toJson(), json::object());

  const json nulls = {{"energy_ws", nullptr},   {"mean_current_a", nullptr}, {"mean_power_w", nullptr},
                      {"specific_resistance", nullptr}, {"time_s", nullptr}, {"outcome", nullptr},
                      {"control_steps", nullptr}, {"energy_by_leg_ws", nullptr}, {"link", nullptr}};
  const TrialRecord t = TrialRecord::fromJson(nulls);
  ASSERT_TRUE(t.energy_ws && t.mean_current_a && t.mean_power_w && t.specific_resistance && t.time_s);
  EXPECT_TRUE(std::isnan(*t.energy_ws));  // a null figure is there, without a value
  EXPECT_TRUE(std::isnan(valueOrNaN(t.mean_power_w)));
  EXPECT_FALSE(t.outcome);  // not typed, kept as it was
  EXPECT_FALSE(t.control_steps);
  EXPECT_FALSE(t.energy_by_leg_ws);
  EXPECT_FALSE(t.link);
  EXPECT_EQ(t.toJson(), nulls);
  EXPECT_EQ(t.toJson().dump(), nulls.dump());

  TrialRecord w;  // a writer's NaN is null on disk
  w.energy_ws = std::nan("");
  w.energy_by_group_ws = std::map<std::string, double>{{"TC", std::nan("")}};
  EXPECT_EQ(w.toJson().dump(), "{\"energy_by_group_ws\":{\"TC\":null},\"energy_ws\":null}");
}

TEST(TrialRecord, OldSpellingsRead) {
  const TrialRecord a = TrialRecord::fromJson(json{{"energy_Ws", 12.5}, {"energy_by_group", {{"TC", 1.0}}},
                                                   {"energy_by_leg", {{"R0", 2.0}}}});
  EXPECT_EQ(a.energy_ws, 12.5);
  EXPECT_EQ(a.energy_by_group_ws, (std::map<std::string, double>{{"TC", 1.0}}));
  EXPECT_EQ(a.energy_by_leg_ws, (std::map<std::string, double>{{"R0", 2.0}}));
  EXPECT_EQ(a.toJson(), (json{{"energy_ws", 12.5}, {"energy_by_group_ws", {{"TC", 1.0}}}, {"energy_by_leg_ws", {{"R0", 2.0}}}}))
      << "written back under the current keys only";

  // A trial summary's layout: the figures inside "energetics" (which is kept as it is).
  const json summary = {{"energetics", {{"energy_ws", 3.0}, {"specific_resistance", 4.0},
                                        {"energy_by_group_ws", {{"BJ", 5.0}}}, {"energy_by_leg_ws", {{"BJ", 6.0}}}}}};
  const TrialRecord s = TrialRecord::fromJson(summary);
  EXPECT_EQ(s.energy_ws, 3.0);
  EXPECT_EQ(s.specific_resistance, 4.0);
  EXPECT_EQ(s.energy_by_group_ws, (std::map<std::string, double>{{"BJ", 5.0}}));
  EXPECT_EQ(s.energy_by_leg_ws, (std::map<std::string, double>{{"BJ", 6.0}}));
  EXPECT_EQ(s.other, summary);

  // The current key first; an old one only when the current holds no value.
  EXPECT_EQ(TrialRecord::fromJson(json{{"energy_ws", 1.0}, {"energy_Ws", 2.0}}).energy_ws, 1.0);
  EXPECT_EQ(TrialRecord::fromJson(json{{"energy_ws", nullptr}, {"energy_Ws", 2.0}}).energy_ws, 2.0);
  EXPECT_EQ(TrialRecord::fromJson(json{{"energy_ws", "x"}, {"energetics", {{"energy_ws", 3.0}}}}).energy_ws, 3.0);
  EXPECT_EQ(TrialRecord::fromJson(json{{"energy_by_group_ws", 1}, {"energy_by_group", {{"TC", 1.0}}}}).energy_by_group_ws,
            (std::map<std::string, double>{{"TC", 1.0}}));
}

TEST(TrialRecord, MistypedFieldsAreToleratedAndKeptAsTheyWere) {
  const json bad = {{"outcome", 3},       {"reason", json::array()}, {"time_s", "fast"}, {"control_steps", 2.5},
                    {"reflex_periods", "many"}, {"link", "up"}, {"energy_by_group_ws", {{"TC", "x"}, {"BJ", 1.0}}},
                    {"distance_m", true}};
  TrialRecord t;
  EXPECT_NO_THROW(t = TrialRecord::fromJson(bad));
  EXPECT_FALSE(t.outcome || t.reason || t.time_s || t.control_steps || t.reflex_periods || t.link || t.distance_m);
  EXPECT_TRUE(std::isnan(valueOrNaN(t.time_s)));
  ASSERT_TRUE(t.energy_by_group_ws);
  EXPECT_TRUE(std::isnan(t.energy_by_group_ws->at("TC")));  // a non-number entry reads NaN (no value)
  EXPECT_EQ(t.energy_by_group_ws->at("BJ"), 1.0);
  json back = t.toJson();
  EXPECT_EQ(back["time_s"], "fast");
  EXPECT_EQ(back["control_steps"], 2.5);
  EXPECT_EQ(back["outcome"], 3);
  EXPECT_EQ(back["link"], "up");
  EXPECT_EQ(back["energy_by_group_ws"]["TC"], nullptr);
  // Not an object at all: nothing typed, nothing thrown.
  EXPECT_EQ(TrialRecord::fromJson(json::array({1, 2})).toJson(), json::object());
  EXPECT_EQ(TrialRecord::fromJson(json(nullptr)).toJson(), json::object());
}

TEST(TrialRecord, StoreAndUnknownFieldsSurviveAReadAndAWrite) {
  const json line = json::parse(
      R"({"control_steps": 80, "distance_m": 0.0396, "energy_ws": null, "experiment": "heatmap",
          "key": "h=0.040/c=0.03/config=learned-x5/rep=0", "kind": "trial", "outcome": "timeout",
          "params": {"c": 0.03, "config": "learned-x5", "rho1": 0.3}, "series": "series/x", "wall_s": 1.5,
          "cpu_s": 1.25, "from_a_later_amos": {"a": [1, 2]}, "time_s": 7.999999999999428})");
  const TrialRecord t = TrialRecord::fromJson(line);
  EXPECT_EQ(t.outcome, "timeout");
  EXPECT_EQ(t.other["key"], "h=0.040/c=0.03/config=learned-x5/rep=0");
  EXPECT_EQ(t.toJson(), line);
  EXPECT_EQ(t.toJson().dump(), line.dump());
  json rec = {{"key", "k"}};  // writeTo adds to the store's fields
  t.writeTo(rec);
  EXPECT_EQ(rec["key"], "h=0.040/c=0.03/config=learned-x5/rep=0") << "the read record's own key";
  EXPECT_EQ(rec["from_a_later_amos"]["a"][1], 2);
}

TEST(TrialRecord, BreakdownFromJson) {
  EXPECT_EQ(breakdownFromJson(json{{"TC", 1.5}, {"BJ", 2}}), (std::map<std::string, double>{{"BJ", 2.0}, {"TC", 1.5}}));
  EXPECT_TRUE(std::isnan(breakdownFromJson(json{{"TC", nullptr}}).at("TC")));
  EXPECT_TRUE(breakdownFromJson(json(3)).empty());
}

// Issue 30: the `phases` array (records/PhaseRecord.h). Records written before it (no
// `phases`) load as before and are written back without it; records with it load typed.
TEST(TrialRecord, PhasesLoadAndRecordsWithoutThemStillDo) {
  const json old = {{"key", "obstacle=carpet/omega=1/rep=0"}, {"outcome", "success"}, {"energy_ws", 2158.0}};
  const TrialRecord a = TrialRecord::fromJson(old);
  EXPECT_FALSE(a.phases);
  EXPECT_TRUE(a.succeeded());
  EXPECT_EQ(a.toJson(), old);

  json rec = old;
  rec["phases"] = json::array(
      {{{"name", "approach"}, {"t_start_s", 0.0}, {"t_end_s", 12.5}, {"duration_s", 12.5}, {"control_periods", 338},
        {"mean_power_w", 54.0}, {"energy_ws", 675.0},
        {"energy_by_pair_ws", {{"front", 200.0}, {"middle", 250.0}, {"hind", 215.0}}},
        {"energy_by_group_ws", {{"TC", 180.0}, {"CTr", 290.0}, {"FTi", 195.0}, {"BJ", 10.0}}}},
       {{"name", "front_legs_on"}, {"t_start_s", 12.5}, {"t_end_s", 12.5}, {"duration_s", 0.0}, {"control_periods", 0},
        {"mean_power_w", nullptr}, {"energy_ws", 0.0}, {"energy_by_pair_ws", {{"front", 0.0}, {"middle", 0.0}, {"hind", 0.0}}},
        {"energy_by_group_ws", {{"TC", 0.0}, {"CTr", 0.0}, {"FTi", 0.0}, {"BJ", 0.0}}}, {"note", "kept"}}});
  const TrialRecord b = TrialRecord::fromJson(rec);
  ASSERT_TRUE(b.phases);
  ASSERT_EQ(b.phases->size(), 2u);
  const PhaseRecord& p = (*b.phases)[0];
  EXPECT_EQ(p.name, "approach");
  EXPECT_DOUBLE_EQ(p.t_end_s, 12.5);
  EXPECT_EQ(p.control_periods, 338);
  EXPECT_DOUBLE_EQ(p.energy_by_pair_ws.at("middle"), 250.0);
  EXPECT_DOUBLE_EQ(p.energy_by_group_ws.at("BJ"), 10.0);
  EXPECT_TRUE(std::isnan((*b.phases)[1].mean_power_w));  // null reads NaN
  EXPECT_FALSE(b.other.contains("phases"));
  EXPECT_EQ(b.toJson(), rec);  // written back as read, the unknown "note" too

  // Not an array of named objects: left untyped, written back unchanged.
  for (const json& bad : {json("approach"), json::array({json{{"t_start_s", 0}}}), json::array({1, 2})}) {
    json r = old;
    r["phases"] = bad;
    const TrialRecord c = TrialRecord::fromJson(r);
    EXPECT_FALSE(c.phases) << bad.dump();
    EXPECT_EQ(c.toJson(), r) << bad.dump();
  }
}
