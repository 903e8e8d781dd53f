// Tolerant field readers for records, summaries and tables read back from files: a field
// may be absent, null or of another type (docs/results.md: readers ignore what they do not
// know), so each reader returns its fallback instead of throwing. One set for app/ and
// reports/ (the strict readers that name a bad field are the loaders', e.g. Weights.cpp).
#pragma once

#include <limits>
#include <nlohmann/json.hpp>
#include <string>

namespace amos::records {

// j[key] when j is an object holding a number there, else `fallback`.
double numberOr(const nlohmann::json& j, const char* key,
                double fallback = std::numeric_limits<double>::quiet_NaN());
// j[key] when a string, else `fallback`.
std::string textOr(const nlohmann::json& j, const char* key, const std::string& fallback = "");
// true only when j[key] is the boolean true.
bool isTrue(const nlohmann::json& j, const char* key);
// A number as a whole count: its value truncated when within +-1e15, else 0 (absent: 0).
long countOr0(const nlohmann::json& j, const char* key);
// j[key] when an object, else an empty object (e.g. a record's "params").
const nlohmann::json& objectOrEmpty(const nlohmann::json& j, const char* key);

}  // namespace amos::records
