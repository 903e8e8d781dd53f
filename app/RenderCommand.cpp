// amos render: an animation (GIF, or MP4 through ffmpeg) of one trial's time series, side and
// top view over its obstacle; the drawing is in render/ (docs/reports.md).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "app/Cli.h"
#include "model/Description.h"
#include "plot/Gnuplot.h"
#include "render/Animation.h"
#include "render/AnimationFile.h"
#include "reports/Inputs.h"
#include "reports/Report.h"
#include "common/Plural.h"
#include "common/Provenance.h"

namespace amos::app {

int renderCommand(const std::vector<std::string>& args);
const CommandRegistration kRenderRegistration{"render", "an animation (GIF or MP4) of one trial's time series", renderCommand};

namespace {

namespace fs = std::filesystem;

double number(const po::variables_map& vm, const std::string& opt, double lo, double hi, bool lo_open, const char* range) {
  const std::string v = vm[opt].as<std::string>();
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (end == v.c_str() || *end != '\0' || !std::isfinite(x) || x > hi || (lo_open ? x <= lo : x < lo))
    throw UsageError("render: --" + opt + " must be a number in " + range + ", got '" + v + "'");
  return x;
}

void parseSize(const std::string& v, int* w, int* h) {
  const auto x = v.find('x');
  auto whole = [](const std::string& s, int lo, int hi, int* out) {
    if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos) return false;
    *out = std::atoi(s.c_str());
    return *out >= lo && *out <= hi;
  };
  if (x == std::string::npos || !whole(v.substr(0, x), 160, 1920, w) || !whole(v.substr(x + 1), 120, 1080, h))
    throw UsageError("render: --size must be WxH with W in [160, 1920] and H in [120, 1080] pixels, got '" + v + "'");
}

}  // namespace

int renderCommand(const std::vector<std::string>& args) {
  po::options_description o("render options");
  o.add_options()
      ("out", po::value<std::string>(), "the animation to write: FILE.gif (gnuplot) or FILE.mp4 (gnuplot and ffmpeg)")
      ("fps", po::value<std::string>()->default_value("10"), "frames per second of playback, in [1, 50]")
      ("speed", po::value<std::string>(), "playback speed: simulated seconds per second, in (0, 100] (default 1, or the smallest whole speed whose frames fit the cap)")
      ("size", po::value<std::string>()->default_value("800x600"), "frame size WxH in pixels")
      ("from", po::value<std::string>(), "first simulated second to show (default: the trial's start)")
      ("to", po::value<std::string>(), "last simulated second to show (default: the trial's end)")
      ("description", po::value<std::string>(), "robot description for the drawing (default: the trial's, else data/amos2.json)")
      ("gnuplot", po::value<std::string>()->default_value("gnuplot"), "the gnuplot executable")
      ("ffmpeg", po::value<std::string>()->default_value("ffmpeg"), "the ffmpeg executable (MP4 only)");
  std::vector<std::string> opts, inputs;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("-", 0) == 0 && a.size() > 1) {
      opts.push_back(a);
      const bool takesValue = a.find('=') == std::string::npos && a != "--help" && a != "-h";
      if (takesValue && i + 1 < args.size()) opts.push_back(args[++i]);
    } else {
      inputs.push_back(a);
    }
  }
  const std::string epilog =
      "\nTRIAL_DIR is the --out directory of amos trial (timeseries.csv, summary.json) or a kept\n"
      "trial series of amos run. Frames: round((to - from) x fps / speed), at most " +
      std::to_string(reports::kMaxAnimationFrames) +
      "; without --speed a\nlonger trial plays at the smallest whole speed that fits (a 180 s trial at 10 fps: x2).\nEach frame shows the simulated time and the phase (approach, lean, climb, over) above a\n"
      "side and a top view of the robot and its obstacle. GIF needs gnuplot (Debian gnuplot-nox),\n"
      "MP4 also ffmpeg (Debian ffmpeg). Details: docs/reports.md.\n";
  po::variables_map vm;
  if (!parseOptions("render", "TRIAL_DIR --out FILE [options]", o, opts, vm, epilog)) return 0;
  if (inputs.empty()) throw UsageError("render: give the TRIAL_DIR to animate");
  if (inputs.size() > 1) throw UsageError("render: give one TRIAL_DIR, got " + std::to_string(inputs.size()) + " ('" + inputs[1] + "')");
  if (!vm.count("out")) throw UsageError("render: missing --out FILE (.gif or .mp4)");

  reports::AnimationOptions ao;
  ao.fps = number(vm, "fps", 1, 50, false, "[1, 50]");
  if (vm.count("speed")) ao.speed = number(vm, "speed", 0, 100, true, "(0, 100]");
  ao.fit_cap = !vm.count("speed");  // a long trial plays faster rather than being refused
  parseSize(vm["size"].as<std::string>(), &ao.width, &ao.height);
  if (vm.count("from")) ao.from = number(vm, "from", 0, 1e6, false, "[0, 1e6] (simulated seconds)");
  if (vm.count("to")) ao.to = number(vm, "to", 0, 1e6, true, "(0, 1e6] (simulated seconds)");
  if (vm.count("from") && vm.count("to") && !(ao.to > ao.from))
    throw UsageError("render: --to " + vm["to"].as<std::string>() + " must be after --from " + vm["from"].as<std::string>());
  const std::string out = vm["out"].as<std::string>();
  reports::AnimationFormat format;
  try {
    format = reports::animationFormat(out);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("render: --out ") + e.what());
  }
  reports::AnimationTools tools{vm["gnuplot"].as<std::string>(), vm["ffmpeg"].as<std::string>()};
  reports::checkAnimationTools(format, tools);

  const std::string dir = inputs[0];
  if (!fs::is_directory(dir)) throw std::runtime_error(dir + ": not a directory (the --out directory of amos trial)");
  reports::TrialOutput trial{dir, fs::path(dir).lexically_normal().filename().string(), nullptr};
  if (trial.label.empty()) trial.label = dir;
  if (fs::exists(fs::path(dir) / "summary.json")) trial.summary = reports::readJsonFile((fs::path(dir) / "summary.json").string());
  const std::string tsPath = (fs::path(dir) / "timeseries.csv").string();
  if (!fs::is_regular_file(tsPath)) throw std::runtime_error(tsPath + ": no time series (amos trial --out DIR writes it)");
  std::string desc = vm.count("description") ? vm["description"].as<std::string>() : "";
  if (!desc.empty()) model::loadDescription(desc);  // a bad description is named as such
  if (desc.empty() && trial.summary.is_object() && trial.summary.contains("description") && trial.summary["description"].is_string())
    // absolute in older summaries, relative to the trial's directory (or data/REL) since issue #34
    if (const std::string d = amos::resolveRecordedPath(trial.summary["description"].get<std::string>(), dir); fs::exists(d))
      desc = d;
  if (desc.empty()) desc = reports::defaultDescriptionPath();
  const reports::RobotGeometry g = reports::readGeometry(desc);
  const std::string obstacle = trial.summary.is_object() && trial.summary.contains("obstacle") && trial.summary["obstacle"].is_string()
                                   ? trial.summary["obstacle"].get<std::string>()
                                   : "none";
  reports::ObstacleProfile profile;
  try {
    profile = reports::obstacleProfile(obstacle, g.trunk_length / 2);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(dir + "/summary.json: \"obstacle\": " + e.what());
  }
  const reports::CsvTable ts = reports::readCsv(tsPath);
  if (!ts.skipped_partial.empty()) std::cerr << "amos render: note: " << ts.skipped_partial << "\n";
  reports::Animation anim;
  try {
    anim = reports::makeAnimation(trial.label, trial.summary, ts, g, profile, ao, format, "render.gif");
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("render: ") + e.what());
  }
  for (const std::string& n : anim.notices) std::cerr << "amos render: note: " << n << "\n";
  reports::writeAnimation(anim, format, ao.fps, out, tools);
  // Where each phase starts, in simulated time.
  std::string phases;
  for (std::size_t k = 0; k < anim.phases.size(); ++k)
    if (k == 0 || anim.phases[k] != anim.phases[k - 1])
      phases += (phases.empty() ? "" : ", ") + anim.phases[k] + " from " + reports::num(anim.times[k], "%.2f") + " s";
  std::cout << "wrote " << out << ": " << amos::plural(anim.frames, "frame") << " at " << reports::num(ao.fps) << " fps (speed x"
            << reports::num(anim.speed) << "); phases: " << phases << "\n";
  return 0;
}

}  // namespace amos::app
