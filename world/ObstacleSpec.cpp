#include "world/ObstacleSpec.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/SplitFields.h"

namespace amos::world {

double KeySpec::def() const { return required ? 0 : std::stod(text); }

ObstacleSpec ObstacleSpec::parse(const std::string& text) {
  ObstacleSpec s;
  const auto colon = text.find(':');
  s.kind_ = text.substr(0, colon);
  if (colon != std::string::npos) {
    // Every item counts, an empty last one too ("h=0.1," would lose nothing visible but hide
    // a key that was meant to follow): an empty one is refused, naming its place.
    const std::vector<std::string> items = splitFields(text.substr(colon + 1));
    for (size_t i = 0; i < items.size(); ++i) {
      const std::string& item = items[i];
      if (item.empty())
        throw std::invalid_argument("obstacle '" + s.kind_ + "': empty item " + std::to_string(i + 1) + " of " +
                                    std::to_string(items.size()) + " in '" + text + "' (items are key=value, separated by ',')");
      const auto eq = item.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
        throw std::invalid_argument("obstacle '" + s.kind_ + "': expected key=value, got '" + item + "'");
      const std::string key = item.substr(0, eq);
      if (s.kv_.count(key)) throw std::invalid_argument("obstacle '" + s.kind_ + "': key '" + key + "' given twice");
      s.kv_[key] = item.substr(eq + 1);
    }
  }
  return s;
}

void ObstacleSpec::declare(const std::vector<KeySpec>& keys) {
  std::map<std::string, KeySpec> byName;
  for (const KeySpec& k : keys) byName[k.name] = k;
  std::string known;  // numbers, then lists, each in alphabetical order
  for (bool lists : {false, true})
    for (const auto& [n, k] : byName)
      if (k.list == lists) known += (known.empty() ? "" : ", ") + n;
  for (const auto& [k, v] : kv_)
    if (!byName.count(k)) fail("unknown key '" + k + "' (known: " + (known.empty() ? "none" : known) + ")");
  keys_ = byName;
}

double ObstacleSpec::num(const std::string& k) const {
  const KeySpec& key = keys_.at(k);
  auto it = kv_.find(k);
  if (it == kv_.end()) {
    if (key.required) fail("missing key '" + k + "'");
    return key.def();
  }
  const double x = parseNumber(k, it->second);
  if (x < key.lo || x > key.hi) {
    std::ostringstream os;
    os << k << "=" << it->second << " out of range [" << key.lo << ", " << key.hi << "]";
    fail(os.str());
  }
  return x;
}

std::vector<double> ObstacleSpec::list(const std::string& k) const {
  const KeySpec& key = keys_.at(k);
  auto it = kv_.find(k);
  if (it == kv_.end()) fail("missing key '" + k + "'");
  std::vector<double> out;
  const std::vector<std::string> items = splitFields(it->second, '/');
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string& item = items[i];
    if (item.empty())
      fail("key '" + k + "': empty entry " + std::to_string(i + 1) + " of " + std::to_string(items.size()) + " in '" +
           it->second + "' (entries are separated by '/')");
    const double x = parseNumber(k, item);
    if (x < key.lo || x > key.hi) {
      std::ostringstream os;
      os << k << " entry " << item << " out of range [" << key.lo << ", " << key.hi << "]";
      fail(os.str());
    }
    out.push_back(x);
  }
  if (out.empty()) fail("key '" + k + "' needs at least one value");
  return out;
}

void ObstacleSpec::fail(const std::string& what) const {
  throw std::invalid_argument("obstacle '" + kind_ + "': " + what);
}

double ObstacleSpec::parseNumber(const std::string& k, const std::string& s) const {
  try {
    size_t used = 0;
    const double x = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(x)) throw std::invalid_argument(s);
    return x;
  } catch (const std::exception&) {
    fail("key '" + k + "': '" + s + "' is not a number");
  }
}

std::vector<std::pair<std::string, std::string>> looseItems(const std::string& text, std::string* kind) {
  const auto colon = text.find(':');
  *kind = text.substr(0, colon);
  std::vector<std::pair<std::string, std::string>> kv;
  if (colon == std::string::npos) return kv;
  std::stringstream ss(text.substr(colon + 1));
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq != std::string::npos) kv.emplace_back(item.substr(0, eq), item.substr(eq + 1));
  }
  return kv;
}

}  // namespace amos::world
