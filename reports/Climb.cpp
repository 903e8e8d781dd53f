#include "reports/Climb.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "reports/Gnuplot.h"

namespace amos::reports {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

double field(const nlohmann::json& j, const std::string& file, const std::vector<std::string>& path) {
  const nlohmann::json* p = &j;
  std::string name;
  for (const std::string& k : path) {
    name += (name.empty() ? "" : ".") + k;
    if (!p->is_object() || !p->contains(k)) throw InputError(file + ": missing field " + name);
    p = &(*p)[k];
  }
  if (!p->is_number() || !(p->get<double>() > 0)) throw InputError(file + ": field " + name + " must be a positive number");
  return p->get<double>();
}

using V3 = std::array<double, 3>;

V3 cross(const V3& a, const V3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }

struct Pose {
  V3 p{};
  double qw = 1, qx = 0, qy = 0, qz = 0;
  V3 apply(const V3& v) const {  // p + R(q) v
    const V3 u{qx, qy, qz};
    V3 t = cross(u, v);
    for (double& c : t) c *= 2;
    const V3 ut = cross(u, t);
    return {p[0] + v[0] + qw * t[0] + ut[0], p[1] + v[1] + qw * t[1] + ut[1], p[2] + v[2] + qw * t[2] + ut[2]};
  }
};

Pose poseAt(const CsvTable& ts, std::size_t row, const std::string& body) {
  Pose P;
  P.p = {ts.at(row, body + "_x"), ts.at(row, body + "_y"), ts.at(row, body + "_z")};
  P.qw = ts.at(row, body + "_qw");
  P.qx = ts.at(row, body + "_qx");
  P.qy = ts.at(row, body + "_qy");
  P.qz = ts.at(row, body + "_qz");
  return P;
}

const char* kLegs[6] = {"R0", "R1", "R2", "L0", "L1", "L2"};

std::map<std::string, std::string> specKeys(const std::string& spec, std::string* kind) {
  const auto colon = spec.find(':');
  *kind = spec.substr(0, colon);
  std::map<std::string, std::string> kv;
  if (colon == std::string::npos) return kv;
  std::stringstream ss(spec.substr(colon + 1));
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument("obstacle '" + spec + "': expected key=value, got '" + item + "'");
    kv[item.substr(0, eq)] = item.substr(eq + 1);
  }
  return kv;
}

double keyNum(const std::map<std::string, std::string>& kv, const std::string& k, double def, const std::string& spec) {
  const auto it = kv.find(k);
  if (it == kv.end()) {
    if (std::isnan(def)) throw std::invalid_argument("obstacle '" + spec + "': missing key '" + k + "'");
    return def;
  }
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0' || !std::isfinite(v))
    throw std::invalid_argument("obstacle '" + spec + "': key '" + k + "': '" + it->second + "' is not a number");
  return v;
}

ProfilePolygon box(double x0, double x1, double h, bool secondary = false, const std::string& label = "") {
  return {{{x0, 0}, {x0, h}, {x1, h}, {x1, 0}}, secondary, label};
}

}  // namespace

RobotGeometry readGeometry(const std::string& path) {
  const nlohmann::json j = readJsonFile(path);
  RobotGeometry g;
  g.trunk_length = field(j, path, {"trunk", "length"});
  g.front_length = field(j, path, {"trunk", "front_length"});
  g.trunk_height = field(j, path, {"trunk", "height"});
  g.coxa = field(j, path, {"legs", "coxa", "length"});
  g.femur = field(j, path, {"legs", "femur", "length"});
  g.foot_distance = field(j, path, {"legs", "foot", "distance"});
  g.foot_radius = field(j, path, {"legs", "foot", "radius"});
  return g;
}

// Geometry as model/Obstacles.cpp builds it (docs/model.md), cut at the lane centre y = 0.
ObstacleProfile obstacleProfile(const std::string& spec, double front_x) {
  ObstacleProfile P;
  const double none = kNaN;
  std::map<std::string, std::string> kv = specKeys(spec, &P.kind);
  if (P.kind == "none" || P.kind.empty()) {
    P.kind = "none";
    P.face_x = kNaN;
    return P;
  }
  if (P.kind == "step") {
    const double fx = front_x + keyNum(kv, "d", 0.5, spec), h = keyNum(kv, "h", none, spec);
    P.polygons.push_back(box(fx, fx + keyNum(kv, "length", 1.0, spec), h));
    P.face_x = fx, P.height = h;
  } else if (P.kind == "pen") {
    const double a = front_x + keyNum(kv, "d", 0.75, spec), w = keyNum(kv, "thickness", 0.6, spec), h = keyNum(kv, "h", none, spec);
    P.polygons.push_back(box(a, a + w, h));
    P.polygons.push_back(box(-a - w, -a, h));
    P.face_x = a, P.height = h;
  } else if (P.kind == "arena") {
    const double a = front_x + keyNum(kv, "d", 0.75, spec), w = keyNum(kv, "width", 1.0, spec), h = keyNum(kv, "h", none, spec);
    const int levels = static_cast<int>(keyNum(kv, "levels", 12, spec));
    for (int k = 1; k <= levels; ++k) {  // terraces ahead and behind; the last one a plateau
      const double in = a + (k - 1) * w, out = in + (k == levels ? 10.0 : w);
      P.polygons.push_back(box(in, out, k * h));
      P.polygons.push_back(box(-out, -in, k * h));
    }
    P.face_x = a, P.height = h;
  } else if (P.kind == "hetero") {
    const double fx = front_x + keyNum(kv, "d", 0.5, spec), l = keyNum(kv, "left", none, spec), r = keyNum(kv, "right", none, spec);
    // Seen from the left: the left half in front (full colour), the right half behind it.
    if (r > 0) P.polygons.push_back(box(fx, fx + 1.0, r, true, "right half"));
    if (l > 0) P.polygons.push_back(box(fx, fx + 1.0, l, false, "left half"));
    P.face_x = fx, P.height = std::min(l > 0 ? l : r, r > 0 ? r : l);
  } else if (P.kind == "slanted") {
    const double fx = front_x + keyNum(kv, "d", 0.5, spec), h = keyNum(kv, "h", none, spec);
    const double a = keyNum(kv, "angle", 45, spec) * M_PI / 180;
    P.polygons.push_back(box(fx, fx + 1.0 / std::cos(a), h));  // the face crosses y = 0 at fx
    P.face_x = fx, P.height = h;
  } else if (P.kind == "valley") {
    const double fx = front_x + keyNum(kv, "d", 0.5, spec), h = keyNum(kv, "h", none, spec), c = keyNum(kv, "centre", none, spec);
    P.polygons.push_back(box(fx, fx + 1.0, h, true, "sides"));
    if (c > 0) P.polygons.push_back(box(fx, fx + 1.0, c, false, "centre"));
    P.face_x = fx, P.height = c > 0 ? c : h;
  } else if (P.kind == "stairs") {
    const double fx = front_x + keyNum(kv, "d", 0.5, spec), h = keyNum(kv, "h", none, spec);
    std::vector<double> lengths;
    const auto it = kv.find("lengths");
    if (it == kv.end()) throw std::invalid_argument("obstacle '" + spec + "': missing key 'lengths'");
    std::stringstream ss(it->second);
    std::string item;
    while (std::getline(ss, item, '/')) lengths.push_back(keyNum({{"l", item}}, "l", none, spec));
    ProfilePolygon poly;
    double x = fx;
    poly.pts.push_back({fx, 0});
    for (std::size_t i = 0; i < lengths.size(); ++i) {
      poly.pts.push_back({x, h * static_cast<double>(i + 1)});
      x += lengths[i] + (i + 1 == lengths.size() ? 1.0 : 0.0);
      poly.pts.push_back({x, h * static_cast<double>(i + 1)});
    }
    poly.pts.push_back({x, 0});
    P.polygons.push_back(poly);
    P.face_x = fx, P.height = h;
  } else if (P.kind == "ramp") {
    const double fx = front_x + keyNum(kv, "d", 0.5, spec), h = keyNum(kv, "h", none, spec), len = keyNum(kv, "length", 0.3, spec);
    P.polygons.push_back({{{fx - len, 0}, {fx, h}, {fx + 1.0, h}, {fx + 1.0, 0}}, false, ""});
    P.face_x = fx - len, P.height = h;
  } else if (P.kind == "carpet") {
    const double fx = front_x + keyNum(kv, "d", 0.5, spec), h = keyNum(kv, "h", none, spec), run = keyNum(kv, "run", 0.06, spec);
    P.polygons.push_back({{{fx - run, 0}, {fx, h}, {fx + 1.0, h}, {fx + 1.0, 0}}, false, ""});
    P.face_x = fx - run, P.height = h;
  } else {
    P.known = false;
    P.face_x = kNaN;
  }
  return P;
}

ClimbPicture makeClimbPicture(const TrialOutput& trial, const CsvTable& ts, const RobotGeometry& g,
                              const ObstacleProfile& profile) {
  ClimbPicture pic;
  const std::size_t n = ts.rows.size();
  if (n < 2) throw InputError(ts.path + ": fewer than 2 rows; nothing to draw");
  for (const char* b : {"rear", "front"})
    for (const char* k : {"_x", "_z", "_qw"}) ts.index(std::string(b) + k);
  const bool haveBj = ts.has("angle_BJ_rad");

  auto frontTip = [&](std::size_t r) { return poseAt(ts, r, "front").apply({g.front_length, 0, 0}); };
  auto foot = [&](std::size_t r, int leg) {
    const double s = leg >= 3 ? 1 : -1;
    return poseAt(ts, r, std::string(kLegs[leg]) + "_tibia").apply({0, s * g.foot_distance, 0});
  };

  // The instants: approach, leaning, front legs on top, flexion over the edge, the end.
  std::vector<std::pair<std::size_t, std::string>> inst;
  if (profile.known && std::isfinite(profile.face_x)) {
    const double fx = profile.face_x, h = profile.height;
    std::size_t iApp = 0;
    while (iApp < n && frontTip(iApp)[0] < fx - 0.12) ++iApp;
    if (iApp < n) {
      inst.push_back({iApp, "approach"});
      std::size_t iTop = n;
      for (std::size_t r = iApp; r < n && iTop == n; ++r) {
        const V3 a = foot(r, 0), b = foot(r, 3);
        if (a[0] > fx + 0.02 && b[0] > fx + 0.02 && a[2] > 0.6 * h + g.foot_radius && b[2] > 0.6 * h + g.foot_radius) iTop = r;
      }
      if (haveBj) {
        std::size_t iLean = iApp;
        for (std::size_t r = iApp; r < std::min(n, iTop == n ? n : iTop + 1); ++r)
          if (ts.at(r, "angle_BJ_rad") > ts.at(iLean, "angle_BJ_rad")) iLean = r;
        if (iLean != iApp) inst.push_back({iLean, "leaning (BJ up)"});
      }
      if (iTop < n) {
        inst.push_back({iTop, "front legs on top"});
        std::size_t iOver = iTop;
        while (iOver < n && poseAt(ts, iOver, "rear").apply({-g.trunk_length / 2, 0, 0})[0] < fx) ++iOver;
        if (haveBj) {
          std::size_t iFlex = iTop;
          for (std::size_t r = iTop; r < std::min(n, iOver + 1); ++r)
            if (ts.at(r, "angle_BJ_rad") < ts.at(iFlex, "angle_BJ_rad")) iFlex = r;
          if (iFlex != iTop) inst.push_back({iFlex, "flexion over the edge (BJ down)"});
        }
        if (iOver < n) inst.push_back({iOver, "hind end over the face"});
      } else {
        pic.notices.push_back("the front legs never got on top of the obstacle in this trial");
      }
      if (inst.back().first != n - 1) inst.push_back({n - 1, "end of the trial"});
    }
  }
  if (inst.size() < 3) {  // no climb to follow: evenly spaced instants
    inst.clear();
    for (int k = 0; k < 4; ++k) inst.push_back({(n - 1) * static_cast<std::size_t>(k) / 3, k == 0 ? "start" : k == 3 ? "end" : ""});
  }
  std::sort(inst.begin(), inst.end());
  inst.erase(std::unique(inst.begin(), inst.end(), [](const auto& a, const auto& b) { return a.first == b.first; }), inst.end());
  if (inst.size() > 6) inst.erase(inst.begin() + 5, inst.end() - 1);

  // Segments: part 0 right legs, 1 left legs, 2 trunk, 3 right feet, 4 left feet.
  std::vector<std::vector<std::string>> rows;
  auto seg = [&](int panel, int part, const V3& a, const V3& b) {
    rows.push_back({std::to_string(panel), std::to_string(part), num(a[0], "%.5f"), num(a[2], "%.5f"), num(b[0], "%.5f"),
                    num(b[2], "%.5f")});
  };
  const double hz = g.trunk_height / 2;
  std::ostringstream body;
  const int cols = inst.size() <= 4 ? 2 : 3;
  const int nrows = (static_cast<int>(inst.size()) + cols - 1) / cols;
  pic.width = 420 * cols;
  pic.height = 250 * nrows + 50;
  double zmax = std::max(0.26, profile.height + 0.2);
  body << "set size ratio -1\nunset key\nset xlabel \"x [m]\"\nset ylabel \"z [m]\"\nset xtics 0.2\nset ytics 0.1\n"
       << "set grid front\n";
  int obj = 1;
  body << "set object " << obj++ << " rect from graph 0, graph 0 to graph 1, first 0 fc rgb \"#e8e2d6\" fs solid 1.0 noborder back\n";
  for (const ProfilePolygon& poly : profile.polygons) {
    body << "set object " << obj++ << " polygon from ";
    for (std::size_t i = 0; i < poly.pts.size(); ++i)
      body << (i ? " to " : "") << num(poly.pts[i].first, "%.4f") << "," << num(poly.pts[i].second, "%.4f");
    body << " to " << num(poly.pts[0].first, "%.4f") << "," << num(poly.pts[0].second, "%.4f");
    body << (poly.secondary ? " fc rgb \"#e3d9c6\" fs solid 1.0 border lc rgb \"#b5a58a\" dt 2"
                            : " fc rgb \"#c9b48f\" fs solid 1.0 border lc rgb \"#7a6648\"")
         << " back clip\n";
  }
  const std::string obstacle =
      trial.summary.is_object() && trial.summary.contains("obstacle") && trial.summary["obstacle"].is_string()
          ? trial.summary["obstacle"].get<std::string>()
          : "unknown";
  body << "set multiplot layout " << nrows << "," << cols << " title \"" << gpString("obstacle " + obstacle)
       << "; left legs dark, right legs light\" noenhanced font \",16\"\n";
  std::string times;
  for (std::size_t k = 0; k < inst.size(); ++k) {
    const std::size_t r = inst[k].first;
    const int panel = static_cast<int>(k);
    for (int leg = 0; leg < 6; ++leg) {
      const double s = leg >= 3 ? 1 : -1;
      const int part = leg >= 3 ? 1 : 0;
      const std::string L = kLegs[leg];
      const Pose c = poseAt(ts, r, L + "_coxa"), f = poseAt(ts, r, L + "_femur"), t = poseAt(ts, r, L + "_tibia");
      seg(panel, part, c.apply({0, 0, 0}), c.apply({0, s * g.coxa, 0}));
      seg(panel, part, f.apply({0, 0, 0}), f.apply({0, s * g.femur, 0}));
      const V3 tip = t.apply({0, s * g.foot_distance, 0});
      seg(panel, part, t.apply({0, 0, 0}), tip);
      rows.push_back({std::to_string(panel), std::to_string(part + 3), num(tip[0], "%.5f"), num(tip[2], "%.5f"),
                      num(g.foot_radius, "%.5f"), "0"});
    }
    const Pose rear = poseAt(ts, r, "rear"), front = poseAt(ts, r, "front");
    const double x0 = -g.trunk_length / 2, x1 = g.trunk_length / 2 - g.front_length;
    const V3 rc[4] = {rear.apply({x0, 0, -hz}), rear.apply({x1, 0, -hz}), rear.apply({x1, 0, hz}), rear.apply({x0, 0, hz})};
    const V3 fc[4] = {front.apply({0, 0, -hz}), front.apply({g.front_length, 0, -hz}), front.apply({g.front_length, 0, hz}),
                      front.apply({0, 0, hz})};
    for (int e = 0; e < 4; ++e) seg(panel, 2, rc[e], rc[(e + 1) % 4]);
    for (int e = 0; e < 4; ++e) seg(panel, 2, fc[e], fc[(e + 1) % 4]);
    const double cx = rear.p[0] + 0.06;
    const double t = ts.rows[r][0];
    char title[160];
    std::snprintf(title, sizeof title, "t = %.1f s%s%s", t, inst[k].second.empty() ? "" : ": ", inst[k].second.c_str());
    times += (times.empty() ? "" : ", ") + num(t, "%.1f") + " s";
    body << "set title \"" << gpString(title) << "\" noenhanced\n"
         << "set xrange [" << num(cx - 0.34, "%.3f") << ":" << num(cx + 0.34, "%.3f") << "]\n"
         << "set yrange [-0.03:" << num(zmax, "%.3f") << "]\n"
         << "plot \"climb.csv\" using ($1==" << panel
         << " && $2==0 ? $3 : NaN):4:($5-$3):($6-$4) with vectors nohead lw 3 lc rgb \"#9ab8d6\", \\\n"
         << "     \"\" using ($1==" << panel << " && $2==3 ? $3 : NaN):4:5 with circles fs solid 1.0 noborder lc rgb \"#9ab8d6\", \\\n"
         << "     \"\" using ($1==" << panel << " && $2==2 ? $3 : NaN):4:($5-$3):($6-$4) with vectors nohead lw 3 lc rgb \"#222222\", \\\n"
         << "     \"\" using ($1==" << panel << " && $2==1 ? $3 : NaN):4:($5-$3):($6-$4) with vectors nohead lw 3 lc rgb \"#0072B2\", \\\n"
         << "     \"\" using ($1==" << panel << " && $2==4 ? $3 : NaN):4:5 with circles fs solid 1.0 noborder lc rgb \"#0072B2\"\n";
  }
  body << "unset multiplot\n";
  pic.csv = csvText({"panel", "part", "x1_m", "z1_m", "x2_m", "z2_m"}, rows);
  pic.caption = "Side view of " + trial.label + " (obstacle " + obstacle + ") at t = " + times;
  pic.script_body = body.str();
  return pic;
}

}  // namespace amos::reports
