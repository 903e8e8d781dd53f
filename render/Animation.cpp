#include "render/Animation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "plot/Gnuplot.h"
#include "render/ClimbPhases.h"
#include "common/Plural.h"

namespace amos::reports {
namespace {

// Part codes of a frame's data block (columns: part x1 y1 z1 x2 y2 z2; feet: part x y z r).
enum { kRightLeg = 0, kLeftLeg = 1, kTrunkSide = 2, kTrunkTop = 3, kRightFoot = 4, kLeftFoot = 5 };

const char* kLight = "#9ab8d6";  // right legs (behind in the side view)
const char* kDark = "#0072B2";   // left legs
const char* kTrunkColour = "#222222";

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// Polygons as a gnuplot data block: one index per polygon, closed.
std::string polygonBlock(const std::string& name, const std::vector<ProfilePolygon>& polys, bool secondary, int* count) {
  std::ostringstream s;
  *count = 0;
  for (const ProfilePolygon& p : polys) {
    if (p.secondary != secondary || p.pts.empty()) continue;
    s << (*count ? "\n\n" : "");
    for (const auto& [a, b] : p.pts) s << num(a, "%.4f") << " " << num(b, "%.4f") << "\n";
    s << num(p.pts[0].first, "%.4f") << " " << num(p.pts[0].second, "%.4f") << "\n";
    ++*count;
  }
  return *count ? name + " << EOD\n" + s.str() + "EOD\n" : "";
}

std::string polygonPlot(const std::string& name, int count, bool secondary) {
  if (!count) return "";
  return "for [k=0:" + std::to_string(count - 1) + "] " + name + " index k using 1:2 with filledcurves closed " +
         (secondary ? "fc rgb \"#e3d9c6\" fs solid 1.0 border lc rgb \"#b5a58a\"" : "fc rgb \"#c9b48f\" fs solid 1.0 border lc rgb \"#7a6648\"") +
         " notitle, ";
}

// Vectors of one part projected on columns (u, v) of the frame block.
std::string parts(int part, int u, int v, const char* colour) {
  const std::string U = std::to_string(u), V = std::to_string(v), U2 = std::to_string(u + 3), V2 = std::to_string(v + 3);
  return "$R using ($1==" + std::to_string(part) + " ? $" + U + " : NaN):" + V + ":($" + U2 + "-$" + U + "):($" + V2 + "-$" + V +
         ") with vectors nohead lw 3 lc rgb \"" + colour + "\" notitle";
}
std::string feet(int part, int u, int v, const char* colour) {
  return "$R using ($1==" + std::to_string(part) + " ? $" + std::to_string(u) + " : NaN):" + std::to_string(v) +
         ":5 with circles fs solid 1.0 noborder lc rgb \"" + colour + "\" notitle";
}

}  // namespace

FramePlan planFrames(const CsvTable& ts, const AnimationOptions& o) {
  FramePlan P;
  const std::size_t n = ts.rows.size();
  if (n < 2) throw InputError(ts.path + ": fewer than 2 rows; nothing to animate");
  const double first = ts.rows.front()[0], last = ts.rows.back()[0];
  P.t0 = std::isnan(o.from) ? first : std::max(o.from, first);
  P.t1 = std::isnan(o.to) ? last : o.to;
  if (!std::isnan(o.from) && o.from >= last)
    throw std::invalid_argument("--from " + num(o.from) + " is at or past the end of the trial (" + fmt("%.3f", last) + " s simulated)");
  if (P.t1 > last) {
    P.notices.push_back("--to " + num(o.to) + " is past the end of the trial; the animation stops at " + fmt("%.3f", last) + " s");
    P.t1 = last;
  }
  if (!(P.t1 > P.t0))
    throw std::invalid_argument("--to " + num(P.t1) + " is not after the start " + fmt("%.3f", P.t0) + " s (simulated)");
  P.speed = o.speed;
  long frames = std::max(1L, std::lround((P.t1 - P.t0) * o.fps / P.speed));
  if (o.fit_cap && frames > kMaxAnimationFrames) {
    // The smallest whole multiple k of the speed with (t1 - t0) fps / (k speed) <= the cap.
    const long k = static_cast<long>(std::ceil((P.t1 - P.t0) * o.fps / (o.speed * kMaxAnimationFrames) - 1e-9));
    P.speed = o.speed * static_cast<double>(k);
    P.notices.push_back("speed x" + num(P.speed) + " so that the " + fmt("%.3g", P.t1 - P.t0) + " s fit in " +
                        std::to_string(kMaxAnimationFrames) + " frames at " + num(o.fps) + " fps (" +
                        std::to_string(frames) + " at speed x" + num(o.speed) + "); --speed sets it");
    frames = std::max(1L, std::lround((P.t1 - P.t0) * o.fps / P.speed));
  }
  if (frames > kMaxAnimationFrames)
    throw std::invalid_argument(std::to_string(frames) + " frames (" + fmt("%.3g", P.t1 - P.t0) + " s simulated x " + num(o.fps) +
                                " fps / speed " + num(P.speed) + ") exceed the cap of " + std::to_string(kMaxAnimationFrames) +
                                "; raise --speed, lower --fps or narrow --from/--to");
  std::size_t r = 0;
  for (long k = 0; k < frames; ++k) {
    const double t = P.t0 + static_cast<double>(k) * P.speed / o.fps;
    while (r + 1 < n && ts.rows[r + 1][0] <= t + 1e-9) ++r;
    P.times.push_back(t);
    P.rows.push_back(r);
  }
  return P;
}

Animation makeAnimation(const std::string& label, const nlohmann::json& summary, const CsvTable& ts, const RobotGeometry& g,
                        const ObstacleProfile& profile, const AnimationOptions& o, AnimationFormat f,
                        const std::string& output) {
  requirePoseColumns(ts);
  const FramePlan plan = planFrames(ts, o);
  Animation A;
  A.output = output;
  A.frames = static_cast<int>(plan.rows.size());
  A.speed = plan.speed;
  A.notices = plan.notices;
  A.times = plan.times;
  if (!profile.known) A.notices.push_back("obstacle kind '" + profile.kind + "' has no drawing here; the robot is drawn alone");
  const ClimbInstants climb = findClimbInstants(ts, g, profile);
  const std::string obstacle = summary.is_object() && summary.contains("obstacle") && summary["obstacle"].is_string()
                                   ? summary["obstacle"].get<std::string>()
                                   : "none";

  // One scale for both views (equal axes): plot areas placed in screen coordinates, stacked
  // under the title, the side view's height to the top view's as z span to y span.
  const double zmin = -0.03, zmax = std::max(0.3, profile.height + 0.2), zspan = zmax - zmin, yspan = 0.7;
  const double W = o.width, H = o.height;
  const double lm = 48 / W, rm = 1 - 14 / W, titleTop = 1 - 42 / H, gap = 30 / H, bottom = 28 / H;
  const double avail = titleTop - gap - bottom;
  const double sideTop = titleTop, sideBottom = sideTop - avail * zspan / (zspan + yspan), topTop = sideBottom - gap;
  const double pxPerM = avail * H / (zspan + yspan);
  const double xspan = W * (rm - lm) / pxPerM;
  auto margins = [&](double top, double bot) {
    return "set lmargin at screen " + num(lm, "%.4f") + "\nset rmargin at screen " + num(rm, "%.4f") + "\nset tmargin at screen " +
           num(top, "%.4f") + "\nset bmargin at screen " + num(bot, "%.4f") + "\n";
  };

  std::ostringstream s;
  s << "# " << output << ": amos render of " << label << " (obstacle " << obstacle << "), " << amos::plural(A.frames, "frame") << " at "
    << num(o.fps) << " fps, speed x" << num(plan.speed) << ", simulated " << fmt("%.3f", plan.t0) << " - " << fmt("%.3f", plan.t1)
    << " s.\n# Re-run alone: gnuplot THIS_FILE (the frames are the data blocks $R below).\n";
  if (f == AnimationFormat::kGif)
    s << "set terminal gif animate delay " << std::max(1L, std::lround(100 / o.fps)) << " loop 0 size " << o.width << ","
      << o.height << " font \"DejaVu Sans,10\" background \"#ffffff\"\nset output \"" << gpString(output) << "\"\n";
  else
    s << "set terminal pngcairo size " << o.width << "," << o.height << " font \"DejaVu Sans,10\" background rgb \"#ffffff\"\n";
  s << "set grid back lc rgb \"#dddddd\"\nset tics out nomirror\nset border 3\nunset key\nset xtics 0.2\n";
  int ns = 0, ns2 = 0, np = 0, np2 = 0;
  s << polygonBlock("$SIDE", profile.polygons, false, &ns) << polygonBlock("$SIDE2", profile.polygons, true, &ns2)
    << polygonBlock("$PLAN", profile.plan, false, &np) << polygonBlock("$PLAN2", profile.plan, true, &np2);
  s << "side = '" << "plot " << polygonPlot("$SIDE2", ns2, true) << polygonPlot("$SIDE", ns, false)
    << parts(kRightLeg, 2, 4, kLight) << ", " << feet(kRightFoot, 2, 4, kLight) << ", " << parts(kTrunkSide, 2, 4, kTrunkColour)
    << ", " << parts(kLeftLeg, 2, 4, kDark) << ", " << feet(kLeftFoot, 2, 4, kDark) << "'\n";
  s << "top = '" << "plot " << polygonPlot("$PLAN2", np2, true) << polygonPlot("$PLAN", np, false) << parts(kRightLeg, 2, 3, kLight)
    << ", " << feet(kRightFoot, 2, 3, kLight) << ", " << parts(kLeftLeg, 2, 3, kDark) << ", " << feet(kLeftFoot, 2, 3, kDark)
    << ", " << parts(kTrunkTop, 2, 3, kTrunkColour) << "'\n";

  auto row = [](int part, const V3& a, const V3& b) {
    return std::to_string(part) + " " + num(a[0], "%.4f") + " " + num(a[1], "%.4f") + " " + num(a[2], "%.4f") + " " +
           num(b[0], "%.4f") + " " + num(b[1], "%.4f") + " " + num(b[2], "%.4f") + "\n";
  };
  for (std::size_t k = 0; k < plan.rows.size(); ++k) {
    const std::size_t r = plan.rows[k];
    const RobotShape shape = robotShapeAt(ts, r, g);
    s << "# frame " << k << "\n$R << EOD\n";
    for (const Segment3& sg : shape.segments) s << row(sg.part == kTrunk ? kTrunkSide : sg.part == kTrunkPlan ? kTrunkTop : sg.part, sg.a, sg.b);
    for (const Foot& ft : shape.feet)
      s << (ft.part == kLeftLegs ? kLeftFoot : kRightFoot) << " " << num(ft.c[0], "%.4f") << " " << num(ft.c[1], "%.4f") << " "
        << num(ft.c[2], "%.4f") << " " << num(g.foot_radius, "%.4f") << " 0 0\n";
    s << "EOD\n";
    const std::string phase = climbPhase(climb, r);
    A.phases.push_back(phase);
    const double cx = poseAt(ts, r, "rear").p[0] + 0.06;
    if (f == AnimationFormat::kMp4) s << "set output \"" << fmt("frame_%05.0f.png", static_cast<double>(k)) << "\"\n";
    s << "set multiplot title \"simulated t = " << fmt("%.2f", plan.times[k]) << " s     phase: " << phase
      << "\\nobstacle " << gpString(obstacle) << "   left legs dark, right legs light\" noenhanced\n"
      << "set xrange [" << num(cx - xspan / 2, "%.4f") << ":" << num(cx + xspan / 2, "%.4f") << "]\n"
      << margins(sideTop, sideBottom) << "set yrange [" << num(zmin, "%.3f") << ":" << num(zmax, "%.3f") << "]\n"
      << "set ytics 0.1\nset format x \"\"\n"
      << "set label 1 \"side, from the left: x, z [m]\" at graph 0.01, graph 0.9 front\n"
      << "set object 1 rect from graph 0, graph 0 to graph 1, first 0 fc rgb \"#e8e2d6\" fs solid 1.0 noborder behind\n@side\n"
      << "unset object 1\n" << margins(topTop, bottom) << "set yrange [" << num(-yspan / 2, "%.3f") << ":"
      << num(yspan / 2, "%.3f") << "]\nset format x \"% h\"\n"
      << "set label 1 \"top: x, y [m] (y to the left)\" at graph 0.01, graph 0.95 front\n@top\nunset multiplot\n";
  }
  if (f == AnimationFormat::kMp4) s << "unset output\n";
  A.script = s.str();
  return A;
}

}  // namespace amos::reports
