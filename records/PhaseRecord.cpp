#include "records/PhaseRecord.h"

#include <climits>
#include <cmath>

#include "records/TrialRecord.h"

namespace amos::records {

using nlohmann::json;

namespace {

json number(double v) { return std::isnan(v) ? json(nullptr) : json(v); }

}  // namespace

json PhaseRecord::toJson() const {
  json j = other;
  j["name"] = name;
  j["t_start_s"] = number(t_start_s);
  j["t_end_s"] = number(t_end_s);
  j["duration_s"] = number(duration_s);
  if (control_periods) j["control_periods"] = *control_periods;
  j["mean_power_w"] = number(mean_power_w);
  j["energy_ws"] = number(energy_ws);
  for (const auto& [key, m] : {std::pair<const char*, const std::map<std::string, double>*>{"energy_by_pair_ws", &energy_by_pair_ws},
                               {"energy_by_group_ws", &energy_by_group_ws}}) {
    json o = json::object();
    for (const auto& [part, v] : *m) o[part] = number(v);
    j[key] = o;
  }
  return j;
}

std::optional<std::vector<PhaseRecord>> phasesFromJson(const json& a) {
  if (!a.is_array()) return std::nullopt;
  std::vector<PhaseRecord> out;
  for (const json& e : a) {
    if (!e.is_object() || !e.contains("name") || !e["name"].is_string()) return std::nullopt;
    PhaseRecord p;
    p.other = e;
    p.name = e["name"].get<std::string>();
    p.other.erase("name");
    auto num = [&](const char* k, double& f) {
      if (e.contains(k) && (e[k].is_number() || e[k].is_null())) {
        f = e[k].is_number() ? e[k].get<double>() : PhaseRecord::kNaN;
        p.other.erase(k);
      }
    };
    num("t_start_s", p.t_start_s);
    num("t_end_s", p.t_end_s);
    num("duration_s", p.duration_s);
    num("mean_power_w", p.mean_power_w);
    num("energy_ws", p.energy_ws);
    const json* n = e.contains("control_periods") ? &e["control_periods"] : nullptr;
    if (n && n->is_number_integer() && (!n->is_number_unsigned() || n->get<unsigned long long>() <= LONG_MAX)) {
      p.control_periods = e["control_periods"].get<long>();
      p.other.erase("control_periods");
    }
    for (const auto& [k, m] : {std::pair<const char*, std::map<std::string, double>*>{"energy_by_pair_ws", &p.energy_by_pair_ws},
                               {"energy_by_group_ws", &p.energy_by_group_ws}})
      if (e.contains(k) && e[k].is_object()) {
        *m = breakdownFromJson(e[k]);
        p.other.erase(k);
      }
    out.push_back(std::move(p));
  }
  return out;
}

json phasesToJson(const std::vector<PhaseRecord>& phases) {
  json a = json::array();
  for (const PhaseRecord& p : phases) a.push_back(p.toJson());
  return a;
}

}  // namespace amos::records
