#include "reports/Inputs.h"
#include "common/StopFlag.h"
#include "reports/RunDedup.h"
#include "common/LineReader.h"
#include "common/ParseJson.h"
#include "common/Plural.h"
#include "records/JsonFields.h"
#include "world/Gaits.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace amos::reports {
namespace fs = std::filesystem;
namespace {

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// Whether p exists; something that is not a regular file there (a directory, a device) is
// an error, not "absent".
bool present(const fs::path& p) {
  std::error_code ec;
  if (!fs::exists(p, ec)) return false;
  if (!isFile(p)) throw InputError(p.string() + ": not a regular file (a directory or a device?); cannot read it");
  return true;
}

nlohmann::json readJsonIfExists(const fs::path& p) {
  return present(p) ? readJsonFile(p.string()) : nlohmann::json();
}

}  // namespace

double Record::param(const std::string& name) const {
  return records::numberOr(records::objectOrEmpty(j, "params"), name.c_str());
}

std::string Record::paramText(const std::string& name) const {
  if (!j.contains("params") || !j["params"].is_object()) return "";
  const auto& p = j["params"];
  if (!p.contains(name) || p[name].is_null()) return "";
  return p[name].is_string() ? p[name].get<std::string>() : p[name].dump();
}

double Record::num(const std::string& name) const { return records::numberOr(j, name.c_str()); }

const std::vector<std::string>& gaitNames() {
  static const std::vector<std::string> n = [] {
    std::vector<std::string> v;
    for (const world::Gait& g : world::gaits()) v.push_back(g.name);
    return v;
  }();
  return n;
}
int gaitIndex(const std::string& name) {
  const auto& n = gaitNames();
  const auto it = std::find(n.begin(), n.end(), name);
  return it == n.end() ? -1 : static_cast<int>(it - n.begin());
}
std::string gaitOf(const Record& r) {
  const std::string g = r.paramText("gait");
  if (!g.empty()) return g;
  const double c = r.param("c");
  if (std::isnan(c)) return "";
  for (const world::Gait& gait : world::gaits())
    if (std::abs(c - gait.c) < 1e-6) return gait.name;
  char buf[32];
  std::snprintf(buf, sizeof buf, "c=%.3g", c);
  return buf;
}

namespace {

ResultsDir readResultsDir(const fs::path& dir) {
  ResultsDir r;
  r.path = dir.string();
  r.manifest = readJsonIfExists(dir / "manifest.json");
  if (!r.manifest.is_null() && !r.manifest.is_object())
    throw InputError((dir / "manifest.json").string() + ":1: expected a JSON object");
  const fs::path rec = dir / "records.jsonl";
  if (present(rec)) {
    // Streamed (common/LineReader.h): memory is the records kept, not the file's text too.
    const std::string path = rec.string();
    auto onLine = [&](std::string_view text, long i, bool complete) {
      if (i % 4096 == 0) throwIfStopRequested(path + ": reading (at line " + std::to_string(i) + ")");
      if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
      const std::string where = path + ":" + std::to_string(i);
      if (text.find_first_not_of(" \t") == std::string::npos) return;
      nlohmann::json j;
      try {
        j = parseJson(std::string(text), where);
      } catch (const JsonInputError& e) {  // too deep, a key twice (a crash's partial line is neither)
        throw InputError(e.what());
      } catch (const nlohmann::json::parse_error& e) {
        if (!complete) {  // docs/results.md: a crash leaves a trailing partial line
          r.partial_notices.push_back(where + ": partial last line (an interrupted run); skipped");
          return;  // it is the last line
        }
        throw InputError(where + ": not valid JSON (" + e.what() + ")");
      } catch (const nlohmann::json::exception& e) {  // out_of_range: 1e400
        throw InputError(where + ": not valid JSON (" + e.what() + ")");
      }
      if (!j.is_object()) throw InputError(where + ": expected a JSON object per line");
      Record R;
      R.file = path;
      R.line = static_cast<int>(i);
      for (const char* k : {"key", "experiment", "kind"})
        if (!j.contains(k) || !j[k].is_string()) throw InputError(where + ": missing string \"" + k + "\"");
      if (j.contains("params") && !j["params"].is_object()) throw InputError(where + ": \"params\" must be an object");
      R.key = j["key"];
      R.experiment = j["experiment"];
      R.kind = j["kind"];
      if (j.contains("outcome") && j["outcome"].is_string()) R.outcome = j["outcome"];
      R.j = std::move(j);
      r.records.push_back(std::move(R));
    };
    try {
      forEachLine(path, kLineFileLimit, onLine);
    } catch (const amos::Interrupted&) {  // a stop signal, not a bad file
      throw;
    } catch (const InputError&) {
      throw;
    } catch (const std::runtime_error& e) {  // cannot open or read, too large (as readWhole)
      throw InputError(e.what());
    }
  }
  const fs::path w = dir / "weights.json";
  if (isFile(w)) {
    r.weights = readJsonFile(w.string());
    r.weights_path = w.string();
    if (!r.weights.is_object() || !r.weights.contains("cells") || !r.weights["cells"].is_array())
      throw InputError(w.string() + ":1: expected an object with a \"cells\" array (format amos-weights-1)");
  }
  const fs::path series = dir / "series";
  std::error_code ec;
  if (fs::is_directory(series, ec)) {
    std::vector<fs::path> found;
    for (auto it = fs::recursive_directory_iterator(series, ec); it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (ec) break;
      const std::string name = it->path().filename().string();
      if (name == "learning.csv" || name == "timeseries.csv") found.push_back(it->path());
    }
    std::sort(found.begin(), found.end());
    std::map<std::string, std::string> experimentOfSeries;
    for (const Record& R : r.records)
      if (R.j.contains("series") && R.j["series"].is_string()) {
        std::string s = R.j["series"];
        while (!s.empty() && s.back() == '/') s.pop_back();
        experimentOfSeries[s] = R.experiment;
      }
    for (const fs::path& f : found) {
      Series s;
      s.dir = f.parent_path().string();
      s.key = fs::relative(f.parent_path(), series).generic_string();
      s.learning = f.filename() == "learning.csv";
      for (const std::string& cand : {"series/" + s.key, s.key, "series/" + s.key + "/" + f.filename().string()})
        if (experimentOfSeries.count(cand)) s.experiment = experimentOfSeries[cand];
      r.series.push_back(s);
    }
  }
  return r;
}

}  // namespace

Inputs readInputs(const std::vector<std::string>& paths) {
  Inputs in;
  if (paths.empty()) throw InputError("no results given");
  // Of the paths read so far: a directory given again is read once, with one note for all its
  // repeats (issue 33, class 9: one note per repeat made 32 000 notes, each through PathNames).
  std::map<std::string, std::string> canonical;
  std::map<std::string, std::pair<std::string, long>> repeats;  // first path -> (first repeat, count)
  std::vector<std::string> repeatOrder;
  for (const std::string& p : paths) {
    throwIfStopRequested("reading the inputs (at " + p + ")");
    const fs::path dir(p);
    std::error_code ec;
    if (!fs::exists(dir, ec)) throw InputError(p + ": no such file or directory");
    if (!fs::is_directory(dir, ec)) throw InputError(p + ": not a directory (give the directory that holds the results)");
    const std::string c = fs::canonical(dir, ec).string();
    if (!ec && canonical.count(c)) {
      auto [it, added] = repeats.try_emplace(canonical[c], p, 0);
      if (added) repeatOrder.push_back(canonical[c]);
      ++it->second.second;
      continue;
    }
    canonical[c] = p;
    if (present(dir / "manifest.json") || fs::exists(dir / "records.jsonl", ec)) {
      ResultsDir r = readResultsDir(dir);
      if (r.manifest.is_object() && r.manifest.value("format", nlohmann::json()) == "amos-report-1")
        throw InputError(p + ": is a report bundle (amos report --out), not results; give the results it was made from");
      std::map<std::string, int> counts;
      for (const Record& R : r.records) ++counts[R.experiment];
      std::string what = "results directory";
      if (r.manifest.is_object() && r.manifest.contains("experiment"))
        what += " of experiment " + (r.manifest["experiment"].is_string() ? r.manifest["experiment"].get<std::string>()
                                                                          : r.manifest["experiment"].dump());
      what += " (" + amos::plural(r.records.size(), "record");
      for (const auto& [e, n] : counts) what += ", " + e + ": " + std::to_string(n);
      if (r.manifest.is_object() && r.manifest.contains("command") && r.manifest["command"].is_array())
        for (const nlohmann::json& a : r.manifest["command"])
          if (a == "--quick") what += ", a quick run (amos run --quick)";
      if (!r.weights.is_null()) what += ", weights.json";
      if (!r.series.empty()) what += ", " + amos::plural(r.series.size(), "kept series", "kept series");
      what += ")";
      in.recognised.push_back(p + ": " + what);
      for (const Series& s : r.series) {
        const nlohmann::json summary = readJsonIfExists(fs::path(s.dir) / "summary.json");
        const std::string label = p + " series " + s.key;
        if (s.learning) in.learns.push_back({s.dir, label, summary});
        else in.trials.push_back({s.dir, label, summary});
      }
      in.results.push_back(std::move(r));
    } else if (isFile(dir / "validation.json")) {
      in.validations.push_back({p, readJsonFile((dir / "validation.json").string())});
      in.recognised.push_back(p + ": validation (amos validate --out)");
    } else if (isFile(dir / "cpg_rhythm.json")) {
      in.cpgs.push_back({p, readJsonFile((dir / "cpg_rhythm.json").string())});
      in.recognised.push_back(p + ": CPG rhythm against c (amos cpg --out)");
    } else if (isFile(dir / "learning.csv")) {
      in.learns.push_back({p, p, readJsonIfExists(dir / "summary.json")});
      in.recognised.push_back(p + ": learning run (amos learn --out)");
    } else if (isFile(dir / "timeseries.csv") || isFile(dir / "summary.json")) {
      in.trials.push_back({p, p, readJsonIfExists(dir / "summary.json")});
      in.recognised.push_back(p + ": single trial (amos trial --out)");
    } else {
      throw InputError(p + ": not a results directory: none of manifest.json, records.jsonl (amos run), validation.json "
                           "(amos validate), cpg_rhythm.json (amos cpg), learning.csv (amos learn), summary.json/timeseries.csv (amos trial)");
    }
  }
  for (const std::string& first : repeatOrder) {
    const auto& [again, n] = repeats[first];
    in.notes.push_back(again + ": the same directory as " + first + "; read once" +
                       (n > 1 ? " (given " + std::to_string(n) + " more times)" : ""));
  }
  dedupRuns(in);
  for (const auto& t : in.trials)
    if (!t.summary.is_null() && !t.summary.is_object()) throw InputError(t.dir + "/summary.json:1: expected a JSON object");
  for (const auto& l : in.learns)
    if (!l.summary.is_null() && !l.summary.is_object()) throw InputError(l.dir + "/summary.json:1: expected a JSON object");
  for (const auto& v : in.validations)
    if (!v.summary.is_object()) throw InputError(v.dir + "/validation.json:1: expected a JSON object");
  for (const auto& g : in.cpgs)
    if (!g.doc.is_object() || !g.doc.contains("rows") || !g.doc["rows"].is_array() || g.doc["rows"].empty())
      throw InputError(g.dir + "/cpg_rhythm.json:1: expected an object with a non-empty \"rows\" array (amos cpg)");
  return in;
}

}  // namespace amos::reports
