#include "model/Obstacles.h"

#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

using SimTK::Rotation;
using SimTK::Vec3;

namespace amos::model {
namespace {

constexpr double kDeg = M_PI / 180.0;
const double kW = kLaneHalfWidth;

struct Key {
  bool required;
  double def, lo, hi;
};

// Parsed "name:k=v,k=v" with typed, range-checked access.
class Spec {
 public:
  Spec(std::string kind, std::map<std::string, std::string> kv) : kind_(std::move(kind)), kv_(std::move(kv)) {}
  void declare(const std::map<std::string, Key>& keys, const std::set<std::string>& lists = {}) {
    for (const auto& [k, v] : kv_)
      if (!keys.count(k) && !lists.count(k)) {
        std::string known;
        for (const auto& [n, _] : keys) known += (known.empty() ? "" : ", ") + n;
        for (const auto& n : lists) known += (known.empty() ? "" : ", ") + n;
        fail("unknown key '" + k + "' (known: " + (known.empty() ? "none" : known) + ")");
      }
    keys_ = keys;
  }
  double num(const std::string& k) const {
    const Key& key = keys_.at(k);
    auto it = kv_.find(k);
    if (it == kv_.end()) {
      if (key.required) fail("missing key '" + k + "'");
      return key.def;
    }
    const double x = parse(k, it->second);
    if (x < key.lo || x > key.hi) {
      std::ostringstream os;
      os << k << "=" << it->second << " out of range [" << key.lo << ", " << key.hi << "]";
      fail(os.str());
    }
    return x;
  }
  std::vector<double> list(const std::string& k, double lo, double hi) const {
    auto it = kv_.find(k);
    if (it == kv_.end()) fail("missing key '" + k + "'");
    std::vector<double> out;
    std::stringstream ss(it->second);
    std::string item;
    while (std::getline(ss, item, '/')) {
      const double x = parse(k, item);
      if (x < lo || x > hi) {
        std::ostringstream os;
        os << k << " entry " << item << " out of range [" << lo << ", " << hi << "]";
        fail(os.str());
      }
      out.push_back(x);
    }
    if (out.empty()) fail("key '" + k + "' needs at least one value");
    return out;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("obstacle '" + kind_ + "': " + what);
  }

 private:
  double parse(const std::string& k, const std::string& s) const {
    try {
      size_t used = 0;
      const double x = std::stod(s, &used);
      if (used != s.size() || !std::isfinite(x)) throw std::invalid_argument(s);
      return x;
    } catch (const std::exception&) {
      fail("key '" + k + "': '" + s + "' is not a number");
    }
  }
  std::string kind_;
  std::map<std::string, std::string> kv_;
  std::map<std::string, Key> keys_;
};

Spec parseSpec(const std::string& text, std::string& kind) {
  const auto colon = text.find(':');
  kind = text.substr(0, colon);
  std::map<std::string, std::string> kv;
  if (colon != std::string::npos) {
    std::stringstream ss(text.substr(colon + 1));
    std::string item;
    while (std::getline(ss, item, ',')) {
      const auto eq = item.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
        throw std::invalid_argument("obstacle '" + kind + "': expected key=value, got '" + item + "'");
      const std::string key = item.substr(0, eq);
      if (kv.count(key)) throw std::invalid_argument("obstacle '" + kind + "': key '" + key + "' given twice");
      kv[key] = item.substr(eq + 1);
    }
  }
  return Spec(kind, kv);
}

const Key kH{true, 0, 0.001, 0.40};
const Key kD{false, 0.5, 0.0, 10.0};

// Axis-aligned box from corner bounds.
void aabb(Terrain& t, double x0, double x1, double y0, double y1, double height, const std::string& label,
          double friction = -1) {
  t.addBox(Vec3((x0 + x1) / 2, (y0 + y1) / 2, height / 2), Vec3((x1 - x0) / 2, (y1 - y0) / 2, height / 2),
           Rotation(), label, friction);
}

// A slab whose top face is the plane through the segment from `a` to `b` (both at the
// top surface), spanning `width` across; its body lies under that surface.
void slope(Terrain& t, const Vec3& a, const Vec3& b, const Vec3& across, double width, const std::string& label,
           double friction = -1) {
  const double thickness = 0.2;
  const Vec3 along = (b - a) / (b - a).norm();
  Vec3 side = across / across.norm();
  Vec3 normal = SimTK::cross(along, side);
  if (normal[2] < 0) normal = -normal, side = -side;  // keep the frame right-handed
  const Rotation R(SimTK::Mat33(along[0], side[0], normal[0],
                                along[1], side[1], normal[1],
                                along[2], side[2], normal[2]), true);
  const Vec3 centre = (a + b) / 2 - normal * (thickness / 2);
  t.addBox(centre, Vec3((b - a).norm() / 2, width / 2, thickness / 2), R, label, friction);
}

}  // namespace

Terrain makeTerrain(const std::string& text, double frontX) {
  std::string kind;
  Spec s = parseSpec(text, kind);
  Terrain t;
  t.spec = text;
  if (kind == "none" || kind.empty()) {
    s.declare({});
    return t;
  }
  if (kind == "step") {
    s.declare({{"h", kH}, {"d", kD}, {"length", {false, 1.0, 0.05, 20}}});
    const double fx = frontX + s.num("d");
    aabb(t, fx, fx + s.num("length"), -kW, kW, s.num("h"), "step");
    t.faceX = fx;
  } else if (kind == "pen") {
    s.declare({{"h", kH}, {"d", {false, 0.75, 0.05, 5}}, {"thickness", {false, 0.6, 0.05, 5}}});
    const double a = frontX + s.num("d"), w = s.num("thickness"), h = s.num("h");
    aabb(t, a, a + w, -a - w, a + w, h, "pen front");
    aabb(t, -a - w, -a, -a - w, a + w, h, "pen back");
    aabb(t, -a, a, a, a + w, h, "pen left");
    aabb(t, -a, a, -a - w, -a, h, "pen right");
    t.faceX = a;
  } else if (kind == "arena") {
    // Autonomous learning without resets: terraces around the start, each a square ring
    // one step h higher than the ring inside it, so every climb leads to a new face, and
    // after an avoidance half turn the robot walks back across and meets the opposite one.
    // h from 1 cm: a climb is counted from a 5 mm rise (app/Learning.cpp).
    s.declare({{"h", {true, 0, 0.01, 0.40}}, {"d", {false, 0.75, 0.05, 5}}, {"width", {false, 1.0, 0.3, 5}},
               {"levels", {false, 12, 1, 40}}});
    const double a = frontX + s.num("d"), w = s.num("width"), h = s.num("h");
    const double levels = s.num("levels");
    if (levels != std::floor(levels)) s.fail("levels must be a whole number");
    for (int k = 1; k <= static_cast<int>(levels); ++k) {
      const double in = a + (k - 1) * w, out = in + (k == levels ? 10.0 : w), top = k * h;  // the last: a plateau
      const std::string name = "arena level " + std::to_string(k);
      aabb(t, in, out, -out, out, top, name + " front");
      aabb(t, -out, -in, -out, out, top, name + " back");
      aabb(t, -in, in, in, out, top, name + " left");
      aabb(t, -in, in, -out, -in, top, name + " right");
    }
    t.faceX = a;
  } else if (kind == "hetero") {
    s.declare({{"left", {true, 0, 0, 0.4}}, {"right", {true, 0, 0, 0.4}}, {"d", kD}});
    const double fx = frontX + s.num("d"), l = s.num("left"), r = s.num("right");
    if (l <= 0 && r <= 0) s.fail("left or right must be > 0");
    if (l > 0) aabb(t, fx, fx + 1.0, 0, kW, l, "hetero left");
    if (r > 0) aabb(t, fx, fx + 1.0, -kW, 0, r, "hetero right");
    t.faceX = fx;
  } else if (kind == "slanted") {
    s.declare({{"h", kH}, {"angle", {false, 45, 0, 75}}, {"d", kD}});
    const double fx = frontX + s.num("d"), h = s.num("h"), a = s.num("angle") * kDeg;
    const Rotation R(a, SimTK::ZAxis);
    const double len = 1.0, wid = 2 * kW / std::cos(a) + 2 * len * std::tan(a);
    t.addBox(Vec3(fx, 0, h / 2) + R * Vec3(len / 2, 0, 0), Vec3(len / 2, wid / 2, h / 2), R, "slanted");
    t.faceX = fx;
  } else if (kind == "valley") {
    s.declare({{"h", kH}, {"centre", {true, 0, 0, 0.4}}, {"centre_width", {false, 0.3, 0.05, 1.5}},
               {"slope_width", {false, 0.3, 0.02, 1.0}}, {"d", kD}});
    const double fx = frontX + s.num("d"), h = s.num("h"), c = s.num("centre");
    const double cw = s.num("centre_width") / 2, sw = s.num("slope_width"), len = 1.0;
    if (c >= h) s.fail("centre must be lower than h");
    if (cw + sw >= kW) s.fail("centre_width/2 + slope_width must stay inside the 1 m half lane");
    if (c > 0) aabb(t, fx, fx + len, -cw, cw, c, "valley centre");
    for (int side : {+1, -1}) {
      const std::string name = side > 0 ? "valley left" : "valley right";
      if (side > 0) aabb(t, fx, fx + len, cw + sw, kW, h, name);
      else aabb(t, fx, fx + len, -kW, -cw - sw, h, name);
      slope(t, Vec3(fx + len / 2, side * cw, c), Vec3(fx + len / 2, side * (cw + sw), h), Vec3(1, 0, 0), len,
            name + " slope");
    }
    t.faceX = fx;
  } else if (kind == "stairs") {
    s.declare({{"h", kH}, {"d", kD}}, {"lengths"});
    const double fx = frontX + s.num("d"), h = s.num("h");
    const std::vector<double> lengths = s.list("lengths", 0.02, 5.0);
    if (lengths.size() > 12) s.fail("at most 12 steps");
    double x = fx;
    for (size_t i = 0; i < lengths.size(); ++i) {
      const double x1 = x + lengths[i] + (i + 1 == lengths.size() ? 1.0 : 0.0);
      aabb(t, x, x1, -kW, kW, h * static_cast<double>(i + 1), "stair " + std::to_string(i + 1));
      x = x + lengths[i];
    }
    t.faceX = fx;
  } else if (kind == "ramp") {
    s.declare({{"h", kH}, {"length", {false, 0.3, 0.02, 5.0}}, {"d", kD}});
    const double fx = frontX + s.num("d"), h = s.num("h"), len = s.num("length");
    if (s.num("d") < len) s.fail("d must be at least the ramp length (the ramp starts d - length ahead)");
    aabb(t, fx, fx + 1.0, -kW, kW, h, "ramp box");
    slope(t, Vec3(fx - len, 0, 0), Vec3(fx, 0, h), Vec3(0, 1, 0), 2 * kW, "ramp slope");
    t.faceX = fx - len;
  } else if (kind == "carpet") {
    // Experiment 6: a box whose front is covered by a draped carpet. The drape is a slope
    // from the floor `run` ahead of the face up to the top edge; box top and drape have the
    // carpet's friction. run = 0 is a carpet-covered step. Why run = 6 cm: docs/model.md.
    s.declare({{"h", kH}, {"run", {false, 0.06, 0.0, 1.0}}, {"d", kD}, {"friction", {false, 1.0, 0.05, 3.0}}});
    const double fx = frontX + s.num("d"), h = s.num("h"), run = s.num("run"), mu = s.num("friction");
    if (s.num("d") < run) s.fail("d must be at least run (the drape starts d - run ahead)");
    aabb(t, fx, fx + 1.0, -kW, kW, h, "carpet box", mu);
    if (run > 0) slope(t, Vec3(fx - run, 0, 0), Vec3(fx, 0, h), Vec3(0, 1, 0), 2 * kW, "carpet drape", mu);
    t.faceX = fx - run;
  } else {
    throw std::invalid_argument("unknown obstacle '" + kind +
                                "' (known: none, step, pen, arena, hetero, slanted, valley, stairs, ramp, carpet)");
  }
  return t;
}

std::string obstacleHelp() {
  return "Obstacle SPEC (lengths in m, angles in degrees; d = distance from the robot's front to the obstacle):\n"
         "  none\n"
         "  step:h=H[,d=0.5,length=1.0]\n"
         "  pen:h=H[,d=0.75,thickness=0.6]            walls all around the start\n"
         "  arena:h=H[,d=0.75,width=1.0,levels=12]    square terraces around the start, each h higher\n"
         "  hetero:left=H1,right=H2[,d=0.5]           two heights, left/right half\n"
         "  slanted:h=H[,angle=45,d=0.5]              face turned by angle about the vertical\n"
         "  valley:h=H,centre=HC[,centre_width=0.3,slope_width=0.3,d=0.5]\n"
         "  stairs:h=H,lengths=L1/L2/...[,d=0.5]\n"
         "  ramp:h=H[,length=0.3,d=0.5]               box covered by a slope of that length\n"
         "  carpet:h=H[,run=0.06,d=0.5,friction=1.0]  box under a draped carpet: slope of horizontal run\n"
         "                                            from the floor to the top edge, the carpet's friction\n";
}

}  // namespace amos::model
