// "What the study found, and what the model shows" (issue #34): each of the study's claims
// (data/study_claims.json: the claim's text, the bundle section it belongs to, the rule that
// judges it) against these inputs — the model's result in words with its n, and a verdict
// computed by the rule, never typed. Opens summary.md and index.html.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "reports/Inputs.h"
#include "reports/Section.h"

namespace amos::reports {

struct Finding {
  std::string id, claim, section, label;  // section: the bundle's anchor; label: "Fig. 9"
  std::string model;    // what the model shows, in words with the numbers
  std::string n;        // how many runs stand behind it ("n = 5 runs per cell")
  std::string verdict;  // "agrees", "departs", "too few runs" (to decide it) or "not run" (no records)
};

// The verdicts' words.
inline const char* kAgrees = "agrees";
inline const char* kDeparts = "departs";
inline const char* kTooFew = "too few runs";
inline const char* kNotRun = "not run";

// One rule applied: the claim's `rule` object ({"kind": ..., parameters}) against the inputs.
// Throws std::runtime_error for an unknown kind (a claims file newer than this amos).
Finding judgeClaim(const nlohmann::json& claim, const Inputs& in);

// Every claim of the claims document ({"claims": [...]}), in its order.
std::vector<Finding> judgeClaims(const nlohmann::json& claims, const Inputs& in);

// data/study_claims.json (dataDir()); throws InputError naming the file when it is malformed.
nlohmann::json loadStudyClaims();

// The findings as the pages show them: a sentence and one table row per claim
// (claim | the model | n | verdict | section), links to the sections of index.html.
std::string findingsMd(const std::vector<Finding>& f, const std::string& page);  // page: "index.html" or ""
std::string findingsHtml(const std::vector<Finding>& f);

}  // namespace amos::reports
