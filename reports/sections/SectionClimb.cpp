// The robot climbing: a side view of one trial and its animation.
#include "reports/sections/Builders.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <new>
#include <set>
#include <sstream>

#include "common/Plural.h"
#include "common/Provenance.h"
#include "plot/Gnuplot.h"
#include "render/Animation.h"
#include "render/Climb.h"
#include "render/RobotPose.h"
#include "reports/SectionKit.h"

namespace amos::reports {
namespace fs = std::filesystem;
using nlohmann::json;

// The same trial as an animation (side and top view, time and phase; docs/reports.md): at
// 10 fps, sped up so that it plays in at most 30 s.
static void climbAnimation(const TrialOutput& trial, const CsvTable& ts, const RobotGeometry& g, const ObstacleProfile& prof,
                    const ReportOptions& o, Bundle& b, Section& s) {
  AnimationOptions ao;
  ao.width = 640, ao.height = 480;
  const double span = ts.rows.back()[0] - ts.rows.front()[0];
  ao.speed = std::max(1.0, std::ceil(span / 30));
  const Animation a = makeAnimation(trial.label, trial.summary, ts, g, prof, ao, AnimationFormat::kGif, "climb_animation.gif");
  b.write("figures/climb_animation.gp", a.script);
  runGnuplot(o.gnuplot, (b.root() / "figures").string(), "climb_animation.gp");
  if (!fs::is_regular_file(b.root() / "figures" / "climb_animation.gif"))
    throw std::runtime_error("gnuplot did not write figures/climb_animation.gif");
  s.animations.push_back({"The trial as an animation", "figures/climb_animation.gif"});
  s.files.push_back({"animation (GIF)", "figures/climb_animation.gif"});
  s.files.push_back({"its gnuplot script", "figures/climb_animation.gp"});
  s.remarks.push_back("The animation (figures/climb_animation.gif, " + amos::plural(a.frames, "frame") + " at 10 fps, " +
                      num(ao.speed) + "x the simulated time) shows the same trial from the side and from above, with the "
                      "simulated time and the phase of the climb (approach, lean, climb, over) in each frame; "
                      "amos render makes it in other sizes, spans and speeds, or as MP4.");
  for (const std::string& n : a.notices) s.remarks.push_back("Note (animation): " + n + ".");
}

// The climbing picture.
std::optional<Section> climbSection(const SectionInput& si) {
  const Inputs& in = si.in;
  const ReportOptions& o = si.o;
  Bundle& b = si.b;
  Section s{"climb", "The robot climbing (side view)", "", "", {}, {}, {}, {}, {}, {}};
  auto obstacleOf = [](const TrialOutput& t) {
    return t.summary.is_object() && t.summary.contains("obstacle") && t.summary["obstacle"].is_string()
               ? t.summary["obstacle"].get<std::string>() : std::string();
  };
  auto hasSeries = [](const TrialOutput& t) { return fs::exists(fs::path(t.dir) / "timeseries.csv"); };
  const TrialOutput* pick = nullptr;
  for (int pass = 0; pass < 3 && !pick; ++pass)
    for (const TrialOutput& t : in.trials) {
      if (pick || !hasSeries(t)) continue;
      const std::string ob = obstacleOf(t);
      const bool obstacle = !ob.empty() && ob != "none";
      const bool success = t.summary.is_object() && t.summary.contains("outcome") && t.summary["outcome"] == "success";
      if ((pass == 0 && obstacle && success) || (pass == 1 && obstacle) || pass == 2) pick = &t;
    }
  if (!pick) {
    s.notice = "no trial time series (amos trial --out, or a kept timeseries.csv) among the inputs";
    return s;
  }
  std::string desc = o.description;
  if (desc.empty() && pick->summary.is_object() && pick->summary.contains("description") && pick->summary["description"].is_string())
    // absolute in older summaries, relative to the trial's directory (or data/REL) since issue #34
    if (const std::string d = amos::resolveRecordedPath(pick->summary["description"].get<std::string>(), pick->dir); fs::exists(d))
      desc = d;
  if (desc.empty()) desc = defaultDescriptionPath();
  const RobotGeometry g = readGeometry(desc);
  ObstacleProfile prof;
  try {
    prof = obstacleProfile(obstacleOf(*pick).empty() ? "none" : obstacleOf(*pick), g.trunk_length / 2);
  } catch (const std::invalid_argument& e) {
    throw InputError(pick->dir + "/summary.json: \"obstacle\": " + e.what());
  }
  if (!prof.known) s.remarks.push_back("Obstacle kind '" + prof.kind + "' has no side profile here; the robot is drawn alone.");
  const CsvTable ts = readCsv(pick->dir + "/timeseries.csv");
  if (!ts.skipped_partial.empty()) s.remarks.push_back(ts.skipped_partial);
  ClimbPicture pic = makeClimbPicture(pick->label, pick->summary, ts, g, prof);
  for (const auto& n : pic.notices) s.remarks.push_back("Note: " + n + ".");
  s.figures.push_back(b.figure("climb", "The robot climbing, side view", "", {{"climb.csv", pic.csv}}, pic.width, pic.height,
                               pic.script_body));
  s.sentence = pic.caption + ": each leg segment drawn from its body's origin along its axis (lengths from the robot description " +
               fs::path(desc).filename().string() + "), the trunk's two segments as outlines, over the obstacle's side profile at the lane centre — the "
               "approach, the leaning, the front legs on top and the flexion over the edge.";
  // The animation is an extra: if it cannot be made (a gnuplot without the gif terminal, a
  // series too short), the section keeps its picture and says why.
  try {
    climbAnimation(*pick, ts, g, prof, o, b, s);
  } catch (const std::bad_alloc&) {
    throw;  // out of memory is the report's failure, not a missing extra
  } catch (const std::exception& e) {
    s.remarks.push_back(std::string("No animation: ") + e.what() + ".");
  }
  return s;
}

}  // namespace amos::reports
