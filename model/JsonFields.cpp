#include "model/JsonFields.h"
#include "common/ParseJson.h"
#include "common/ReadFile.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace amos::model {

void JsonFields::fail(const std::string& path, const std::string& what) const {
  throw std::runtime_error(file_ + ": " + path + ": " + what);
}

const nlohmann::json& JsonFields::at(const std::string& path) const {
  const nlohmann::json* node = &root_;
  std::stringstream ss(path);
  std::string key;
  while (std::getline(ss, key, '.')) {
    if (!node->is_object() || !node->contains(key)) fail(path, "missing");
    node = &(*node)[key];
  }
  return *node;
}

double JsonFields::number(const std::string& path) const {
  const auto& v = at(path);
  if (!v.is_number()) fail(path, "expected a number, got " + v.dump());
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(path, "not a finite number");
  return x;
}

double JsonFields::positive(const std::string& path) const {
  const double x = number(path);
  if (!(x > 0)) fail(path, "must be > 0, got " + std::to_string(x));
  return x;
}

double JsonFields::nonNegative(const std::string& path) const {
  const double x = number(path);
  if (x < 0) fail(path, "must be >= 0, got " + std::to_string(x));
  return x;
}

double JsonFields::inRange(const std::string& path, double lo, double hi) const {
  const double x = number(path);
  if (x < lo || x > hi) {
    // %g: std::to_string would print 1e-8 as 0.000000, the bound 1e-5 as 0.000010
    char buf[96];
    std::snprintf(buf, sizeof buf, "must be in [%g, %g], got %g", lo, hi, x);
    fail(path, buf);
  }
  return x;
}

std::string JsonFields::string(const std::string& path) const {
  const auto& v = at(path);
  if (!v.is_string()) fail(path, "expected a string");
  return v.get<std::string>();
}

nlohmann::json parseJsonFile(const std::string& path) {
  const std::string text = readFileLimited(path, kJsonFileLimit);
  try {
    return parseJson(text, path);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e400 (found by fuzzing)
    throw std::runtime_error(path + ": malformed JSON: " + e.what());
  }
}

}  // namespace amos::model
