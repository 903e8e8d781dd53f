// The trial record: what one trial of `amos run heatmap|energy|transfer` leaves in
// records.jsonl beside the store's own fields (key, experiment, kind, params, series, wall_s,
// cpu_s; docs/results.md). One struct and one to/from JSON for its writer
// (experiments/ExperimentRuns) and its readers (the run's tables, the report's energy,
// heatmap and breakdown sections). The on-disk format is the one amos has always written:
// a field is absent when its writer had no value for it, an energy figure is null when the
// trial measured none, and the old spellings (docs/results.md, "Renamed keys") still read.
#pragma once

#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "records/PhaseRecord.h"

namespace amos::records {

struct TrialRecord {
  // Absent (nullopt) when the record does not hold the field; a number field holding NaN is
  // written as null (and null reads as NaN).
  std::optional<std::string> outcome;  // success | reflex | timeout | fell | left-lane | diverged | completed | link-failed
                                       // (records before 2026-12-22: "ended" for completed, and for
                                       // a transfer run's timeout)
  std::optional<std::string> reason;   // why the trial ended, in words
  std::optional<double> time_s, distance_m, lateral_m, speed_m_s, max_pitch_deg, max_roll_deg;
  std::optional<long> control_steps, reflex_periods;
  std::optional<double> max_bj_deg;
  std::optional<double> energy_ws, mean_current_a, mean_power_w, specific_resistance;
  std::optional<std::map<std::string, double>> energy_by_group_ws, energy_by_leg_ws;  // W·s per TC/CTr/FTi/BJ, per leg
  // The phases of the climb reached, in order (records/PhaseRecord.h); absent in records
  // written before issue 30 (2026-12-22) and where the trial had no energy split.
  std::optional<std::vector<PhaseRecord>> phases;
  std::optional<nlohmann::json> link;  // transfer: amos robot's link counters (cycles, valid, skipped, ...), an object
  // Every field this struct does not type, as read: the store's fields, unknown ones, and
  // known ones holding another type (a string time_s, a null outcome). writeTo writes them
  // back unchanged, so a record read and re-written keeps them.
  nlohmann::json other = nlohmann::json::object();

  // outcome == "success".
  bool succeeded() const { return outcome && *outcome == "success"; }

  // Sets `other`'s fields, then the fields held here, in `record` (a NaN number as null).
  void writeTo(nlohmann::json& record) const;
  nlohmann::json toJson() const;
  // Read tolerantly: a field of another type than its own is not typed (kept in `other`),
  // never an error. A figure also reads from its old spellings (energy_Ws; energy_by_group,
  // energy_by_leg; a trial summary's energetics.energy_ws, .specific_resistance,
  // .energy_by_group_ws, .energy_by_leg_ws), first the current key holding a value; it is
  // written back under its current key. A non-number entry of an energy breakdown reads NaN.
  static TrialRecord fromJson(const nlohmann::json& record);
};

// An energy breakdown object ({"TC": 1.5, "BJ": null, ...}) as a map, non-number entries NaN.
std::map<std::string, double> breakdownFromJson(const nlohmann::json& object);

// The figure, NaN when absent (as the tables read it).
inline double valueOrNaN(const std::optional<double>& v) {
  return v ? *v : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace amos::records
