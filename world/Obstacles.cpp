#include "world/Obstacles.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

namespace amos::world {
namespace {

// The kind of a checked spec, its keys declared; throws for a kind the table does not have.
const ObstacleKind& kindOf(ObstacleSpec& s) {
  const ObstacleKind* k = findObstacleKind(s.kind().empty() ? "none" : s.kind());
  if (!k) throw std::invalid_argument("unknown obstacle '" + s.kind() + "' (known: " + obstacleKindNames() + ")");
  s.declare(k->keys);
  return *k;
}

// One kind's syntax in --help: "step:h=H[,d=0.5,length=1.0]".
std::string syntax(const ObstacleKind& k) {
  std::string req, opt;
  for (const KeySpec& key : k.keys) {
    std::string& to = key.required ? req : opt;
    to += (to.empty() ? "" : ",") + key.name + "=" + key.text;
  }
  std::string s = k.name;
  if (!req.empty()) s += ":" + req;
  if (!opt.empty()) s += (req.empty() ? ":[" : "[,") + opt + "]";
  return s;
}

std::string centimetres(double m) {
  const double v = m * 100;
  if (!std::isfinite(v)) return "NaN";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  const std::string s = buf;
  return s == "-0" ? "0" : s;
}

}  // namespace

Obstacle makeObstacle(const std::string& text, double frontX) {
  ObstacleSpec s = ObstacleSpec::parse(text);
  return kindOf(s).build(s, frontX);
}

ObstacleProfile obstacleProfile(const std::string& text, double frontX) {
  ObstacleSpec s = ObstacleSpec::parse(text);
  ObstacleProfile P;
  P.kind = s.kind().empty() ? "none" : s.kind();
  if (!findObstacleKind(P.kind)) {
    P.known = false;
    P.face_x = std::numeric_limits<double>::quiet_NaN();
    return P;
  }
  const ObstacleKind& k = kindOf(s);
  const Obstacle o = k.build(s, frontX);
  P.face_x = k.name == "none" ? std::numeric_limits<double>::quiet_NaN() : o.faceX;  // none: no face
  P.height = k.climbHeight(s);
  k.profile(s, frontX, P);
  return P;
}

double lookupHeight(const std::string& spec) {
  std::string kind;
  const auto items = looseItems(spec, &kind);
  if (kind == "none" || kind.empty()) return 0;
  const ObstacleKind* k = findObstacleKind(kind);
  const std::vector<std::string> keys = k ? k->heightKeys : std::vector<std::string>{"h"};
  if (keys.empty()) return 0;
  std::map<std::string, double> v;  // a key given twice: the last that is a number
  for (const auto& [key, text] : items) {
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) continue;
    try {
      v[key] = std::stod(text);
    } catch (const std::exception&) {
      // not a number: not a height; makeObstacle reports it
    }
  }
  if (v.empty()) throw std::invalid_argument("obstacle '" + spec + "' has no height" + (keys.size() == 1 ? " " + keys[0] : ""));
  double h = -std::numeric_limits<double>::infinity();  // the highest; of several, an absent one counts 0
  for (const std::string& key : keys) h = std::max(h, v.count(key) ? v[key] : 0.0);
  return keys.size() == 1 ? v.begin()->second : h;
}

std::string obstacleHelp() {
  const std::size_t column = 44;  // where the descriptions start
  std::string out = "Obstacle SPEC (lengths in m, angles in degrees; d = distance from the robot's front to the obstacle):\n";
  for (const ObstacleKind& k : obstacleKinds()) {
    std::string line = "  " + syntax(k);
    std::size_t from = 0;
    while (from < k.help.size()) {  // the description, a line at a time
      const std::size_t nl = std::min(k.help.find('\n', from), k.help.size());
      line += std::string(line.size() < column ? column - line.size() : 1, ' ') + k.help.substr(from, nl - from);
      from = nl + 1;
      if (from < k.help.size()) out += line + "\n", line.clear();
    }
    out += line + "\n";
  }
  return out;
}

std::string obstacleKindNames() {
  std::string s;
  for (const ObstacleKind& k : obstacleKinds()) s += (s.empty() ? "" : ", ") + k.name;
  return s;
}

std::string shortObstacleLabel(const std::string& spec) {
  std::string kind;
  std::map<std::string, std::string> kv;  // a key given twice: the last
  for (const auto& [key, text] : looseItems(spec, &kind)) kv[key] = text;
  const ObstacleKind* k = findObstacleKind(kind);
  if (!k || k->shortLabel.empty()) return spec;
  std::string out;
  const std::string& t = k->shortLabel;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const std::size_t close = t[i] == '{' ? t.find('}', i) : std::string::npos;
    if (close == std::string::npos) {
      out += t[i];
      continue;
    }
    const auto it = kv.find(t.substr(i + 1, close - i - 1));
    out += it == kv.end() ? "?" : centimetres(std::strtod(it->second.c_str(), nullptr));
    i = close;
  }
  return out;
}

}  // namespace amos::world
