// The claims file, the table of rule kinds, the loop over the claims and the findings'
// rendering (reports/Findings.h); the rules are in FindingRules.cpp and FindingTrialRules.cpp.
#include "reports/Findings.h"

#include <map>

#include "common/DataDir.h"
#include "reports/FindingKit.h"

namespace amos::reports {
using nlohmann::json;

namespace {
using Rule = Finding (*)(Finding, const nlohmann::json&, const Inputs&);

// The kinds of data/study_claims.json (docs/reports.md, "Findings").
const std::map<std::string, Rule>& rules() {
  using namespace findings;
  static const std::map<std::string, Rule> r = {
      {"cpg_rises", cpgRises},
      {"converges", converges},
      {"rho1_rises_with_h", rho1RisesWithH},
      {"rho1_rises_with_c", rho1RisesWithC},
      {"fast_gaits_fail_high", fastGaitsFailHigh},
      {"limits_coincide", limitsCoincide},
      {"times_within", timesWithin},
      {"all_converge", allConverge},
      {"highest_climbed", highestClimbed},
      {"climbs_higher", climbsHigher},
      {"transfer_succeeds", transferSucceeds},
      {"energy_less", energyLess},
      {"energy_alike", energyAlike},
  };
  return r;
}
}  // namespace

Finding judgeClaim(const json& claim, const Inputs& in) {
  Finding f;
  f.id = findings::text(claim, "id", "");
  f.claim = findings::text(claim, "claim", "");
  f.section = findings::text(claim, "section", "");
  f.label = findings::text(claim, "label", f.section);
  const json rule = claim.contains("rule") && claim["rule"].is_object() ? claim["rule"] : json::object();
  const std::string kind = findings::text(rule, "kind", "");
  const auto it = rules().find(kind);
  if (it == rules().end()) throw std::runtime_error("study claim \"" + f.id + "\": unknown rule kind \"" + kind + "\"");
  return it->second(f, rule, in);
}

json loadStudyClaims() {
  const std::string path = amos::dataDir() + "/study_claims.json";
  const json j = readJsonFile(path);
  if (!j.is_object() || !j.contains("claims") || !j["claims"].is_array())
    throw InputError(path + ": expected an object with an array \"claims\"");
  return j;
}

std::vector<Finding> judgeClaims(const json& claims, const Inputs& in) {
  std::vector<Finding> out;
  for (const json& c : claims.value("claims", json::array()))
    if (c.is_object()) out.push_back(judgeClaim(c, in));
  return out;
}

namespace {
std::string counts(const std::vector<Finding>& f) {
  int agree = 0, depart = 0, few = 0, absent = 0;
  for (const Finding& x : f) (x.verdict == kAgrees ? agree : x.verdict == kDeparts ? depart : x.verdict == kTooFew ? few : absent)++;
  return std::to_string(agree) + " agree, " + std::to_string(depart) + " depart" +
         (few ? ", " + std::to_string(few) + " with too few runs to decide" : "") +
         (absent ? ", " + std::to_string(absent) + " not run in these inputs" : "");
}
const char* kIntro =
    "Each claim of the study (Goldschmidt, Wörgötter & Manoonpong 2014) against what these inputs show; "
    "the verdicts are computed from the records by the rules of amos's data/study_claims.json (docs/reports.md, "
    "\"Findings\"): ";
}  // namespace

std::string findingsMd(const std::vector<Finding>& f, const std::string& page) {
  std::string s = "## What the study found, and what the model shows\n\n" + std::string(kIntro) + counts(f) + ".\n\n" +
                  "| the study | the model | n | verdict | section |\n|---|---|---|---|---|\n";
  for (const Finding& x : f)
    s += "| " + mdCell(x.claim) + " | " + mdCell(x.model) + " | " + mdCell(x.n) + " | **" + x.verdict + "** | " +
         (x.verdict == kNotRun ? mdCell(x.label) : "[" + mdCell(x.label) + "](" + page + "#" + x.section + ")") + " |\n";
  return s;
}

std::string findingsHtml(const std::vector<Finding>& f) {
  std::string s = "<h2 id=\"findings\">What the study found, and what the model shows</h2>\n<p>" + html(kIntro + counts(f)) +
                  ".</p>\n<table class=\"findings\">\n<tr><th>the study</th><th>the model</th><th>n</th><th>verdict</th>"
                  "<th>section</th></tr>\n";
  for (const Finding& x : f)
    s += "<tr><td>" + html(x.claim) + "</td><td>" + html(x.model) + "</td><td>" + html(x.n) + "</td><td class=\"" +
         (x.verdict == kAgrees ? "agrees" : x.verdict == kDeparts ? "departs" : "absent") + "\"><strong>" + html(x.verdict) +
         "</strong></td><td>" +
         (x.verdict == kNotRun ? html(x.label) : "<a href=\"#" + html(x.section) + "\">" + html(x.label) + "</a>") +
         "</td></tr>\n";
  return s + "</table>\n";
}

}  // namespace amos::reports
