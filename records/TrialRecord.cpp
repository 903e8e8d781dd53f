#include "records/TrialRecord.h"

#include <cmath>
#include <initializer_list>
#include <vector>

namespace amos::records {

using nlohmann::json;

namespace {

using Path = std::vector<const char*>;  // {"energetics", "energy_ws"} is j["energetics"]["energy_ws"]

const json* at(const json& j, const Path& path) {
  const json* p = &j;
  for (const char* k : path) {
    if (!p->is_object()) return nullptr;
    const auto it = p->find(k);
    if (it == p->end()) return nullptr;
    p = &*it;
  }
  return p;
}

// Reads the field under `paths` (its current key first, then its old spellings) from `r`:
// the first path whose value `take` accepts. Found at a top-level key, that key (and a
// null or mistyped current key it supersedes) leaves `other`; the current key holding null
// is `null_value` when no path holds a value.
template <typename T, typename Take>
void read(const json& r, json& other, std::initializer_list<Path> paths, std::optional<T>& field, Take take,
          std::optional<T> null_value = std::nullopt) {
  const char* key = paths.begin()->front();
  for (const Path& p : paths) {
    const json* v = at(r, p);
    if (!v) continue;
    std::optional<T> got = take(*v);
    if (!got) continue;
    field = std::move(got);
    other.erase(key);
    if (p.size() == 1) other.erase(p.front());
    return;
  }
  const json* v = at(r, {key});
  if (v && v->is_null() && null_value) {
    field = null_value;
    other.erase(key);
  }
}

std::optional<std::string> takeText(const json& v) {
  return v.is_string() ? std::optional<std::string>(v.get<std::string>()) : std::nullopt;
}
std::optional<double> takeNumber(const json& v) {
  return v.is_number() ? std::optional<double>(v.get<double>()) : std::nullopt;
}
std::optional<long> takeCount(const json& v) {  // a whole number within +-1e15
  if (v.is_number_integer()) return v.get<long>();
  if (!v.is_number()) return std::nullopt;
  const double d = v.get<double>();
  if (!(d >= -1e15 && d <= 1e15) || d != std::floor(d)) return std::nullopt;
  return static_cast<long>(d);
}
std::optional<std::map<std::string, double>> takeBreakdown(const json& v) {
  return v.is_object() ? std::optional<std::map<std::string, double>>(breakdownFromJson(v)) : std::nullopt;
}
std::optional<json> takeObject(const json& v) { return v.is_object() ? std::optional<json>(v) : std::nullopt; }

json number(double v) { return std::isnan(v) ? json(nullptr) : json(v); }

}  // namespace

std::map<std::string, double> breakdownFromJson(const json& o) {
  std::map<std::string, double> m;
  if (!o.is_object()) return m;
  for (const auto& [k, e] : o.items()) m[k] = e.is_number() ? e.get<double>() : std::nan("");
  return m;
}

void TrialRecord::writeTo(json& rec) const {
  for (const auto& [k, v] : other.items()) rec[k] = v;
  auto put = [&](const char* k, const std::optional<double>& v) {
    if (v) rec[k] = number(*v);
  };
  if (outcome) rec["outcome"] = *outcome;
  if (reason) rec["reason"] = *reason;
  put("time_s", time_s);
  put("distance_m", distance_m);
  put("lateral_m", lateral_m);
  put("speed_m_s", speed_m_s);
  put("max_pitch_deg", max_pitch_deg);
  put("max_roll_deg", max_roll_deg);
  if (control_steps) rec["control_steps"] = *control_steps;
  if (reflex_periods) rec["reflex_periods"] = *reflex_periods;
  put("max_bj_deg", max_bj_deg);
  put("energy_ws", energy_ws);
  put("mean_current_a", mean_current_a);
  put("mean_power_w", mean_power_w);
  put("specific_resistance", specific_resistance);
  auto breakdown = [&](const char* k, const std::optional<std::map<std::string, double>>& m) {
    if (!m) return;
    json o = json::object();
    for (const auto& [part, v] : *m) o[part] = number(v);
    rec[k] = o;
  };
  breakdown("energy_by_group_ws", energy_by_group_ws);
  breakdown("energy_by_leg_ws", energy_by_leg_ws);
  if (phases) rec["phases"] = phasesToJson(*phases);
  if (link) rec["link"] = *link;
}

json TrialRecord::toJson() const {
  json j = json::object();
  writeTo(j);
  return j;
}

TrialRecord TrialRecord::fromJson(const json& r) {
  TrialRecord t;
  if (!r.is_object()) return t;
  t.other = r;
  const double nan = std::nan("");
  auto num = [&](const char* k, std::optional<double>& f) { read(r, t.other, {{k}}, f, takeNumber, std::optional<double>(nan)); };
  read(r, t.other, {{"outcome"}}, t.outcome, takeText);
  read(r, t.other, {{"reason"}}, t.reason, takeText);
  num("time_s", t.time_s);
  num("distance_m", t.distance_m);
  num("lateral_m", t.lateral_m);
  num("speed_m_s", t.speed_m_s);
  num("max_pitch_deg", t.max_pitch_deg);
  num("max_roll_deg", t.max_roll_deg);
  read(r, t.other, {{"control_steps"}}, t.control_steps, takeCount);
  read(r, t.other, {{"reflex_periods"}}, t.reflex_periods, takeCount);
  num("max_bj_deg", t.max_bj_deg);
  read(r, t.other, {{"energy_ws"}, {"energy_Ws"}, {"energetics", "energy_ws"}}, t.energy_ws, takeNumber,
       std::optional<double>(nan));
  num("mean_current_a", t.mean_current_a);
  num("mean_power_w", t.mean_power_w);
  read(r, t.other, {{"specific_resistance"}, {"energetics", "specific_resistance"}}, t.specific_resistance, takeNumber,
       std::optional<double>(nan));
  read(r, t.other, {{"energy_by_group_ws"}, {"energy_by_group"}, {"energetics", "energy_by_group_ws"}}, t.energy_by_group_ws,
       takeBreakdown);
  read(r, t.other, {{"energy_by_leg_ws"}, {"energy_by_leg"}, {"energetics", "energy_by_leg_ws"}}, t.energy_by_leg_ws,
       takeBreakdown);
  read(r, t.other, {{"phases"}}, t.phases, phasesFromJson);
  read(r, t.other, {{"link"}}, t.link, takeObject);
  return t;
}

}  // namespace amos::records
