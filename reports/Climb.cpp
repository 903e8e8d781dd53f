#include "reports/Climb.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "reports/ClimbPhases.h"
#include "reports/Gnuplot.h"

namespace amos::reports {
namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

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

// A footprint in the plan (x forward, y left).
ProfilePolygon rect(double x0, double x1, double y0, double y1, bool secondary = false) {
  return {{{x0, y0}, {x0, y1}, {x1, y1}, {x1, y0}}, secondary, ""};
}

const double kW = 1.0;  // half the lane (model/Obstacles.cpp)

}  // namespace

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
    const double len = keyNum(kv, "length", 1.0, spec);
    P.polygons.push_back(box(fx, fx + len, h));
    P.plan.push_back(rect(fx, fx + len, -kW, kW));
    P.face_x = fx, P.height = h;
  } else if (P.kind == "pen") {
    const double a = front_x + keyNum(kv, "d", 0.75, spec), w = keyNum(kv, "thickness", 0.6, spec), h = keyNum(kv, "h", none, spec);
    P.polygons.push_back(box(a, a + w, h));
    P.polygons.push_back(box(-a - w, -a, h));
    P.plan = {rect(a, a + w, -a - w, a + w), rect(-a - w, -a, -a - w, a + w), rect(-a, a, a, a + w), rect(-a, a, -a - w, -a)};
    P.face_x = a, P.height = h;
  } else if (P.kind == "arena") {
    const double a = front_x + keyNum(kv, "d", 0.75, spec), w = keyNum(kv, "width", 1.0, spec), h = keyNum(kv, "h", none, spec);
    const int levels = static_cast<int>(keyNum(kv, "levels", 12, spec));
    for (int k = 1; k <= levels; ++k) {  // terraces ahead and behind; the last one a plateau
      const double in = a + (k - 1) * w, out = in + (k == levels ? 10.0 : w);
      P.polygons.push_back(box(in, out, k * h));
      P.polygons.push_back(box(-out, -in, k * h));
      for (const ProfilePolygon& q : {rect(in, out, -out, out), rect(-out, -in, -out, out), rect(-in, in, in, out), rect(-in, in, -out, -in)})
        P.plan.push_back(q);
    }
    P.face_x = a, P.height = h;
  } else if (P.kind == "hetero") {
    const double fx = front_x + keyNum(kv, "d", 0.5, spec), l = keyNum(kv, "left", none, spec), r = keyNum(kv, "right", none, spec);
    // Seen from the left: the left half in front (full colour), the right half behind it.
    if (r > 0) P.polygons.push_back(box(fx, fx + 1.0, r, true, "right half"));
    if (l > 0) P.polygons.push_back(box(fx, fx + 1.0, l, false, "left half"));
    if (l > 0) P.plan.push_back(rect(fx, fx + 1.0, 0, kW));
    if (r > 0) P.plan.push_back(rect(fx, fx + 1.0, -kW, 0));
    P.face_x = fx, P.height = std::min(l > 0 ? l : r, r > 0 ? r : l);
  } else if (P.kind == "slanted") {
    const double fx = front_x + keyNum(kv, "d", 0.5, spec), h = keyNum(kv, "h", none, spec);
    const double a = keyNum(kv, "angle", 45, spec) * M_PI / 180;
    P.polygons.push_back(box(fx, fx + 1.0 / std::cos(a), h));  // the face crosses y = 0 at fx
    // Plan: the box turned by the angle about z at (fx, 0), as wide as model/Obstacles.cpp makes it.
    const double len = 1.0, hw = kW / std::cos(a) + len * std::tan(a);
    const double ux = std::cos(a), uy = std::sin(a);
    P.plan.push_back({{{fx + hw * uy, -hw * ux}, {fx - hw * uy, hw * ux}, {fx - hw * uy + len * ux, hw * ux + len * uy},
                       {fx + hw * uy + len * ux, -hw * ux + len * uy}}, false, ""});
    P.face_x = fx, P.height = h;
  } else if (P.kind == "valley") {
    const double fx = front_x + keyNum(kv, "d", 0.5, spec), h = keyNum(kv, "h", none, spec), c = keyNum(kv, "centre", none, spec);
    P.polygons.push_back(box(fx, fx + 1.0, h, true, "sides"));
    if (c > 0) P.polygons.push_back(box(fx, fx + 1.0, c, false, "centre"));
    const double cw = keyNum(kv, "centre_width", 0.3, spec) / 2, sw = keyNum(kv, "slope_width", 0.3, spec);
    if (c > 0) P.plan.push_back(rect(fx, fx + 1.0, -cw, cw));
    P.plan.push_back(rect(fx, fx + 1.0, cw, cw + sw, true));
    P.plan.push_back(rect(fx, fx + 1.0, -cw - sw, -cw, true));
    P.plan.push_back(rect(fx, fx + 1.0, cw + sw, kW));
    P.plan.push_back(rect(fx, fx + 1.0, -kW, -cw - sw));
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
      const double x0 = x;
      x += lengths[i] + (i + 1 == lengths.size() ? 1.0 : 0.0);
      poly.pts.push_back({x, h * static_cast<double>(i + 1)});
      P.plan.push_back(rect(x0, x, -kW, kW));
    }
    poly.pts.push_back({x, 0});
    P.polygons.push_back(poly);
    P.face_x = fx, P.height = h;
  } else if (P.kind == "ramp") {
    const double fx = front_x + keyNum(kv, "d", 0.5, spec), h = keyNum(kv, "h", none, spec), len = keyNum(kv, "length", 0.3, spec);
    P.polygons.push_back({{{fx - len, 0}, {fx, h}, {fx + 1.0, h}, {fx + 1.0, 0}}, false, ""});
    P.plan = {rect(fx - len, fx, -kW, kW, true), rect(fx, fx + 1.0, -kW, kW)};
    P.face_x = fx - len, P.height = h;
  } else if (P.kind == "carpet") {
    const double fx = front_x + keyNum(kv, "d", 0.5, spec), h = keyNum(kv, "h", none, spec), run = keyNum(kv, "run", 0.06, spec);
    P.polygons.push_back({{{fx - run, 0}, {fx, h}, {fx + 1.0, h}, {fx + 1.0, 0}}, false, ""});
    if (run > 0) P.plan.push_back(rect(fx - run, fx, -kW, kW, true));
    P.plan.push_back(rect(fx, fx + 1.0, -kW, kW));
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
  requirePoseColumns(ts);

  // The instants: approach, leaning, front legs on top, flexion over the edge, the end.
  std::vector<std::pair<std::size_t, std::string>> inst;
  const ClimbInstants c = findClimbInstants(ts, g, profile);
  const std::size_t never = ClimbInstants::kNever;
  if (c.approach != never) {
    inst.push_back({c.approach, "approach"});
    if (c.lean != never) inst.push_back({c.lean, "leaning (BJ up)"});
    if (c.top != never) {
      inst.push_back({c.top, "front legs on top"});
      if (c.flex != never) inst.push_back({c.flex, "flexion over the edge (BJ down)"});
      if (c.over != never) inst.push_back({c.over, "hind end over the face"});
    } else {
      pic.notices.push_back("the front legs never got on top of the obstacle in this trial");
    }
    if (inst.back().first != n - 1) inst.push_back({n - 1, "end of the trial"});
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
  // First every panel's segments, then one x and z range for all panels that holds every
  // segment and foot (panels centred on the robot clipped legs, and their x ranges differed).
  std::vector<std::string> titles;
  std::string times;
  double xlo = INFINITY, xhi = -INFINITY, zlo = -0.03, zhi = std::max(0.10, profile.height + 0.05);
  auto extend = [&](double x, double z, double r) {
    xlo = std::min(xlo, x - r), xhi = std::max(xhi, x + r), zlo = std::min(zlo, z - r), zhi = std::max(zhi, z + r);
  };
  for (std::size_t k = 0; k < inst.size(); ++k) {
    const std::size_t r = inst[k].first;
    const int panel = static_cast<int>(k);
    const RobotShape shape = robotShapeAt(ts, r, g);
    for (const Segment3& sg : shape.segments)
      if (sg.part != kTrunkPlan) {
        seg(panel, sg.part, sg.a, sg.b);
        extend(sg.a[0], sg.a[2], 0), extend(sg.b[0], sg.b[2], 0);
      }
    for (const Foot& f : shape.feet) {
      rows.push_back({std::to_string(panel), std::to_string(f.part + 3), num(f.c[0], "%.5f"), num(f.c[2], "%.5f"),
                      num(g.foot_radius, "%.5f"), "0"});
      extend(f.c[0], f.c[2], g.foot_radius);
    }
    const double t = ts.rows[r][0];
    char title[160];
    std::snprintf(title, sizeof title, "t = %.1f s%s%s", t, inst[k].second.empty() ? "" : ": ", inst[k].second.c_str());
    titles.push_back(title);
    times += (times.empty() ? "" : ", ") + num(t, "%.1f") + " s";
  }
  // The obstacle's face (and a few cm of its top) in view even when the robot stopped short.
  if (profile.known && profile.height > 0) extend(profile.face_x + 0.06, profile.height, 0);
  const double pad = 0.03;
  xlo -= pad, xhi += pad, zhi += pad;
  zlo = std::min(zlo - 0.01, -0.03);
  const double xspan = xhi - xlo, zspan = zhi - zlo;
  // Two panels a row at a double column's width; a panel's height follows from equal axes.
  const int cols = inst.size() == 1 ? 1 : 2;
  const int nrows = (static_cast<int>(inst.size()) + cols - 1) / cols;
  pic.width = 1050;
  const double plotW = pic.width / cols - 120.0;
  pic.height = static_cast<int>(nrows * (plotW * zspan / xspan + 100) + 60);
  std::ostringstream body;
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
  body << "set multiplot layout " << nrows << "," << cols << " title \"" << gpString("One trial (n = 1), obstacle " + obstacle)
       << "; left legs dark, right legs light\" noenhanced font \",16\"\n";
  body << "set xrange [" << num(xlo, "%.3f") << ":" << num(xhi, "%.3f") << "]\n"
       << "set yrange [" << num(zlo, "%.3f") << ":" << num(zhi, "%.3f") << "]\n";
  for (std::size_t k = 0; k < inst.size(); ++k) {
    const int panel = static_cast<int>(k);
    body << "set title \"" << gpString(titles[k]) << "\" noenhanced\n"
         << "plot \"climb.csv\" using ($1==" << panel
         << " && $2==0 ? $3 : NaN):4:($5-$3):($6-$4) with vectors nohead lw 3 lc rgb \"#9ab8d6\", \\\n"
         << "     \"\" using ($1==" << panel << " && $2==3 ? $3 : NaN):4:5 with circles fs solid 1.0 noborder lc rgb \"#9ab8d6\", \\\n"
         << "     \"\" using ($1==" << panel << " && $2==2 ? $3 : NaN):4:($5-$3):($6-$4) with vectors nohead lw 3 lc rgb \"#222222\", \\\n"
         << "     \"\" using ($1==" << panel << " && $2==1 ? $3 : NaN):4:($5-$3):($6-$4) with vectors nohead lw 3 lc rgb \"#0072B2\", \\\n"
         << "     \"\" using ($1==" << panel << " && $2==4 ? $3 : NaN):4:5 with circles fs solid 1.0 noborder lc rgb \"#0072B2\"\n";
  }
  body << "unset multiplot\n";
  pic.csv = csvText({"panel", "part", "x1_m", "z1_m", "x2_m", "z2_m"}, rows);
  pic.caption = "Side view of one trial (n = 1; " + trial.label + ", obstacle " + obstacle + ") at t = " + times;
  pic.script_body = body.str();
  return pic;
}

}  // namespace amos::reports
