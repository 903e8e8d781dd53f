#include "render/Climb.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "plot/Gnuplot.h"
#include "render/ClimbPhases.h"

namespace amos::reports {

ClimbPicture makeClimbPicture(const std::string& label, const nlohmann::json& summary, const CsvTable& ts,
                              const RobotGeometry& g, const ObstacleProfile& profile) {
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
      summary.is_object() && summary.contains("obstacle") && summary["obstacle"].is_string()
          ? summary["obstacle"].get<std::string>()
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
  pic.caption = "Side view of one trial (n = 1; " + label + ", obstacle " + obstacle + ") at t = " + times;
  pic.script_body = body.str();
  return pic;
}

}  // namespace amos::reports
