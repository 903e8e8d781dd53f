#include "world/ObstacleKinds.h"

#include <algorithm>
#include <cmath>

namespace amos::world {
namespace {

constexpr double kDeg = M_PI / 180.0;
const double kW = kLaneHalfWidth;

// Keys several kinds share.
const KeySpec kH{"h", true, "H", 0.001, 0.40};
KeySpec d(const char* def, double lo, double hi) { return {"d", false, def, lo, hi}; }
const KeySpec kD = d("0.5", 0.0, 10.0);

// Profile pieces: a box standing on the ground seen from the side, a footprint from above.
ProfilePolygon side(double x0, double x1, double h, bool secondary = false, const std::string& label = "") {
  return {{{x0, 0}, {x0, h}, {x1, h}, {x1, 0}}, secondary, label};
}
ProfilePolygon rect(double x0, double x1, double y0, double y1, bool secondary = false) {
  return {{{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}}, secondary, ""};
}

double heightH(const ObstacleSpec& s) { return s.num("h"); }

// --- none
Obstacle buildNone(const ObstacleSpec&, double) { return {}; }
void profileNone(const ObstacleSpec&, double, ObstacleProfile&) {}
double heightNone(const ObstacleSpec&) { return 0; }

// --- step: a box of height h across the lane
Obstacle buildStep(const ObstacleSpec& s, double frontX) {
  Obstacle o;
  const double fx = frontX + s.num("d");
  addAabb(o.boxes, fx, fx + s.num("length"), -kW, kW, s.num("h"), "step");
  o.faceX = fx;
  return o;
}
void profileStep(const ObstacleSpec& s, double frontX, ObstacleProfile& P) {
  const double fx = frontX + s.num("d"), h = s.num("h");
  const double len = s.num("length");
  P.polygons.push_back(side(fx, fx + len, h));
  P.plan.push_back(rect(fx, fx + len, -kW, kW));
}

// --- pen: a square ring of walls around the start
Obstacle buildPen(const ObstacleSpec& s, double frontX) {
  Obstacle o;
  const double a = frontX + s.num("d"), w = s.num("thickness"), h = s.num("h");
  addAabb(o.boxes, a, a + w, -a - w, a + w, h, "pen front");
  addAabb(o.boxes, -a - w, -a, -a - w, a + w, h, "pen back");
  addAabb(o.boxes, -a, a, a, a + w, h, "pen left");
  addAabb(o.boxes, -a, a, -a - w, -a, h, "pen right");
  o.faceX = a;
  return o;
}
void profilePen(const ObstacleSpec& s, double frontX, ObstacleProfile& P) {
  const double a = frontX + s.num("d"), w = s.num("thickness"), h = s.num("h");
  P.polygons.push_back(side(a, a + w, h));
  P.polygons.push_back(side(-a - w, -a, h));
  P.plan = {rect(a, a + w, -a - w, a + w), rect(-a - w, -a, -a - w, a + w), rect(-a, a, a, a + w), rect(-a, a, -a - w, -a)};
}

// --- arena: autonomous learning without resets. Terraces around the start, each a square
// ring one step h higher than the ring inside it, so every climb leads to a new face, and
// after an avoidance half turn the robot walks back across and meets the opposite one.
// h from 1 cm: a climb is counted from a 5 mm rise (sim/Learning.cpp).
Obstacle buildArena(const ObstacleSpec& s, double frontX) {
  Obstacle o;
  const double a = frontX + s.num("d"), w = s.num("width"), h = s.num("h");
  const double levels = s.num("levels");
  if (levels != std::floor(levels)) s.fail("levels must be a whole number");
  for (int k = 1; k <= static_cast<int>(levels); ++k) {
    const double in = a + (k - 1) * w, out = in + (k == levels ? 10.0 : w), top = k * h;  // the last: a plateau
    const std::string name = "arena level " + std::to_string(k);
    addAabb(o.boxes, in, out, -out, out, top, name + " front");
    addAabb(o.boxes, -out, -in, -out, out, top, name + " back");
    addAabb(o.boxes, -in, in, in, out, top, name + " left");
    addAabb(o.boxes, -in, in, -out, -in, top, name + " right");
  }
  o.faceX = a;
  return o;
}
void profileArena(const ObstacleSpec& s, double frontX, ObstacleProfile& P) {
  const double a = frontX + s.num("d"), w = s.num("width"), h = s.num("h");
  const int levels = static_cast<int>(s.num("levels"));
  for (int k = 1; k <= levels; ++k) {  // terraces ahead and behind; the last one a plateau
    const double in = a + (k - 1) * w, out = in + (k == levels ? 10.0 : w);
    P.polygons.push_back(side(in, out, k * h));
    P.polygons.push_back(side(-out, -in, k * h));
    for (const ProfilePolygon& q : {rect(in, out, -out, out), rect(-out, -in, -out, out), rect(-in, in, in, out), rect(-in, in, -out, -in)})
      P.plan.push_back(q);
  }
}

// --- hetero: two heights, the left and the right half of the lane
Obstacle buildHetero(const ObstacleSpec& s, double frontX) {
  Obstacle o;
  const double fx = frontX + s.num("d"), l = s.num("left"), r = s.num("right");
  if (l <= 0 && r <= 0) s.fail("left or right must be > 0");
  if (l > 0) addAabb(o.boxes, fx, fx + 1.0, 0, kW, l, "hetero left");
  if (r > 0) addAabb(o.boxes, fx, fx + 1.0, -kW, 0, r, "hetero right");
  o.faceX = fx;
  return o;
}
void profileHetero(const ObstacleSpec& s, double frontX, ObstacleProfile& P) {
  const double fx = frontX + s.num("d"), l = s.num("left"), r = s.num("right");
  // Seen from the left: the left half in front (full colour), the right half behind it.
  if (r > 0) P.polygons.push_back(side(fx, fx + 1.0, r, true, "right half"));
  if (l > 0) P.polygons.push_back(side(fx, fx + 1.0, l, false, "left half"));
  if (l > 0) P.plan.push_back(rect(fx, fx + 1.0, 0, kW));
  if (r > 0) P.plan.push_back(rect(fx, fx + 1.0, -kW, 0));
}
double climbHetero(const ObstacleSpec& s) {  // the lower half that has a box
  const double l = s.num("left"), r = s.num("right");
  return std::min(l > 0 ? l : r, r > 0 ? r : l);
}

// --- slanted: a box turned by `angle` about the vertical, so its face meets the lane obliquely
Obstacle buildSlanted(const ObstacleSpec& s, double frontX) {
  Obstacle o;
  const double fx = frontX + s.num("d"), h = s.num("h"), a = s.num("angle") * kDeg;
  const Mat3 R = rotationZ(a);
  const double len = 1.0, wid = 2 * kW / std::cos(a) + 2 * len * std::tan(a);
  Box b;
  b.centre = Vec3{fx, 0, h / 2} + R * Vec3{len / 2, 0, 0};
  b.half = {len / 2, wid / 2, h / 2};
  b.R = R;
  b.label = "slanted";
  o.boxes.push_back(b);
  o.faceX = fx;
  return o;
}
void profileSlanted(const ObstacleSpec& s, double frontX, ObstacleProfile& P) {
  const double fx = frontX + s.num("d"), h = s.num("h");
  const double a = s.num("angle") * M_PI / 180;
  P.polygons.push_back(side(fx, fx + 1.0 / std::cos(a), h));  // the face crosses y = 0 at fx
  // Plan: the box turned by the angle about z at (fx, 0), as wide as buildSlanted makes it.
  const double len = 1.0, hw = kW / std::cos(a) + len * std::tan(a);
  const double ux = std::cos(a), uy = std::sin(a);
  P.plan.push_back({{{fx + hw * uy, -hw * ux}, {fx - hw * uy, hw * ux}, {fx - hw * uy + len * ux, hw * ux + len * uy},
                     {fx + hw * uy + len * ux, -hw * ux + len * uy}}, false, ""});
}

// --- valley: sides of height h declining to a lower centre box
Obstacle buildValley(const ObstacleSpec& s, double frontX) {
  Obstacle o;
  const double fx = frontX + s.num("d"), h = s.num("h"), c = s.num("centre");
  const double cw = s.num("centre_width") / 2, sw = s.num("slope_width"), len = 1.0;
  if (c >= h) s.fail("centre must be lower than h");
  if (cw + sw >= kW) s.fail("centre_width/2 + slope_width must stay inside the 1 m half lane");
  if (c > 0) addAabb(o.boxes, fx, fx + len, -cw, cw, c, "valley centre");
  for (int sd : {+1, -1}) {
    const std::string name = sd > 0 ? "valley left" : "valley right";
    if (sd > 0) addAabb(o.boxes, fx, fx + len, cw + sw, kW, h, name);
    else addAabb(o.boxes, fx, fx + len, -kW, -cw - sw, h, name);
    addSlope(o.boxes, Vec3{fx + len / 2, sd * cw, c}, Vec3{fx + len / 2, sd * (cw + sw), h}, Vec3{1, 0, 0}, len,
             name + " slope");
  }
  o.faceX = fx;
  return o;
}
void profileValley(const ObstacleSpec& s, double frontX, ObstacleProfile& P) {
  const double fx = frontX + s.num("d"), h = s.num("h"), c = s.num("centre");
  P.polygons.push_back(side(fx, fx + 1.0, h, true, "sides"));
  if (c > 0) P.polygons.push_back(side(fx, fx + 1.0, c, false, "centre"));
  const double cw = s.num("centre_width") / 2, sw = s.num("slope_width");
  if (c > 0) P.plan.push_back(rect(fx, fx + 1.0, -cw, cw));
  P.plan.push_back(rect(fx, fx + 1.0, cw, cw + sw, true));
  P.plan.push_back(rect(fx, fx + 1.0, -cw - sw, -cw, true));
  P.plan.push_back(rect(fx, fx + 1.0, cw + sw, kW));
  P.plan.push_back(rect(fx, fx + 1.0, -kW, -cw - sw));
}
double climbValley(const ObstacleSpec& s) {  // the centre, where the robot walks
  const double c = s.num("centre");
  return c > 0 ? c : s.num("h");
}

// --- stairs: steps of height h and the given lengths, the last one 1 m longer
Obstacle buildStairs(const ObstacleSpec& s, double frontX) {
  Obstacle o;
  const double fx = frontX + s.num("d"), h = s.num("h");
  const std::vector<double> lengths = s.list("lengths");
  if (lengths.size() > 12) s.fail("at most 12 steps");
  double x = fx;
  for (size_t i = 0; i < lengths.size(); ++i) {
    const double x1 = x + lengths[i] + (i + 1 == lengths.size() ? 1.0 : 0.0);
    addAabb(o.boxes, x, x1, -kW, kW, h * static_cast<double>(i + 1), "stair " + std::to_string(i + 1));
    x = x + lengths[i];
  }
  o.faceX = fx;
  return o;
}
void profileStairs(const ObstacleSpec& s, double frontX, ObstacleProfile& P) {
  const double fx = frontX + s.num("d"), h = s.num("h");
  const std::vector<double> lengths = s.list("lengths");
  ProfilePolygon poly;
  double x = fx;
  poly.pts.push_back({fx, 0});
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    poly.pts.push_back({x, h * static_cast<double>(i + 1)});
    const double x0 = x;
    x += lengths[i] + (i + 1 == lengths.size() ? 1.0 : 0.0);
    poly.pts.push_back({x, h * static_cast<double>(i + 1)});
    P.plan.push_back(rect(x0, x, -kW, kW));
  }
  poly.pts.push_back({x, 0});
  P.polygons.push_back(poly);
}

// --- ramp: a box of height h whose front is covered by a slope starting `length` before it
Obstacle buildRamp(const ObstacleSpec& s, double frontX) {
  Obstacle o;
  const double fx = frontX + s.num("d"), h = s.num("h"), len = s.num("length");
  if (s.num("d") < len) s.fail("d must be at least the ramp length (the ramp starts d - length ahead)");
  addAabb(o.boxes, fx, fx + 1.0, -kW, kW, h, "ramp box");
  addSlope(o.boxes, Vec3{fx - len, 0, 0}, Vec3{fx, 0, h}, Vec3{0, 1, 0}, 2 * kW, "ramp slope");
  o.faceX = fx - len;
  return o;
}
void profileRamp(const ObstacleSpec& s, double frontX, ObstacleProfile& P) {
  const double fx = frontX + s.num("d"), h = s.num("h"), len = s.num("length");
  P.polygons.push_back({{{fx - len, 0}, {fx, h}, {fx + 1.0, h}, {fx + 1.0, 0}}, false, ""});
  P.plan = {rect(fx - len, fx, -kW, kW, true), rect(fx, fx + 1.0, -kW, kW)};
}

// --- carpet (experiment 6): a box whose front is covered by a draped carpet. The drape is
// a slope from the floor `run` ahead of the face up to the top edge; box top and drape have
// the carpet's friction. run = 0 is a carpet-covered step. Why run = 6 cm: docs/model.md.
Obstacle buildCarpet(const ObstacleSpec& s, double frontX) {
  Obstacle o;
  const double fx = frontX + s.num("d"), h = s.num("h"), run = s.num("run"), mu = s.num("friction");
  if (s.num("d") < run) s.fail("d must be at least run (the drape starts d - run ahead)");
  addAabb(o.boxes, fx, fx + 1.0, -kW, kW, h, "carpet box", mu);
  if (run > 0) addSlope(o.boxes, Vec3{fx - run, 0, 0}, Vec3{fx, 0, h}, Vec3{0, 1, 0}, 2 * kW, "carpet drape", mu);
  o.faceX = fx - run;
  return o;
}
void profileCarpet(const ObstacleSpec& s, double frontX, ObstacleProfile& P) {
  const double fx = frontX + s.num("d"), h = s.num("h"), run = s.num("run");
  P.polygons.push_back({{{fx - run, 0}, {fx, h}, {fx + 1.0, h}, {fx + 1.0, 0}}, false, ""});
  if (run > 0) P.plan.push_back(rect(fx - run, fx, -kW, kW, true));
  P.plan.push_back(rect(fx, fx + 1.0, -kW, kW));
}

}  // namespace

const std::vector<ObstacleKind>& obstacleKinds() {
  static const std::vector<ObstacleKind> kinds = {
      {"none", {}, "", buildNone, profileNone, heightNone, {}, ""},
      {"step", {kH, kD, {"length", false, "1.0", 0.05, 20}}, "", buildStep, profileStep, heightH, {"h"}, "box {h} cm"},
      {"pen", {kH, d("0.75", 0.05, 5), {"thickness", false, "0.6", 0.05, 5}}, "walls all around the start", buildPen,
       profilePen, heightH, {"h"}, "box {h} cm"},
      {"arena",
       {{"h", true, "H", 0.01, 0.40}, d("0.75", 0.05, 5), {"width", false, "1.0", 0.3, 5}, {"levels", false, "12", 1, 40}},
       "square terraces around the start, each h higher", buildArena, profileArena, heightH, {"h"}, ""},
      {"hetero", {{"left", true, "H1", 0, 0.4}, {"right", true, "H2", 0, 0.4}, kD}, "two heights, left/right half",
       buildHetero, profileHetero, climbHetero, {"left", "right"}, "hetero {left}/{right} cm"},
      {"slanted", {kH, {"angle", false, "45", 0, 75}, kD}, "face turned by angle about the vertical", buildSlanted,
       profileSlanted, heightH, {"h"}, "slanted {h} cm"},
      {"valley",
       {kH, {"centre", true, "HC", 0, 0.4}, {"centre_width", false, "0.3", 0.05, 1.5},
        {"slope_width", false, "0.3", 0.02, 1.0}, kD},
       "", buildValley, profileValley, climbValley, {"h"}, "valley {h}/{centre} cm"},
      {"stairs", {kH, {"lengths", true, "L1/L2/...", 0.02, 5.0, true}, kD}, "", buildStairs, profileStairs, heightH,
       {"h"}, "stairs {h} cm"},
      {"ramp", {kH, {"length", false, "0.3", 0.02, 5.0}, kD}, "box covered by a slope of that length", buildRamp,
       profileRamp, heightH, {"h"}, "ramp {h} cm"},
      {"carpet", {kH, {"run", false, "0.06", 0.0, 1.0}, kD, {"friction", false, "1.0", 0.05, 3.0}},
       "box under a draped carpet: slope of horizontal run\nfrom the floor to the top edge, the carpet's friction",
       buildCarpet, profileCarpet, heightH, {"h"}, ""},
  };
  return kinds;
}

const ObstacleKind* findObstacleKind(const std::string& name) {
  for (const ObstacleKind& k : obstacleKinds())
    if (k.name == name) return &k;
  return nullptr;
}

}  // namespace amos::world
