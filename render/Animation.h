// A trial you can watch: the robot's side and top view over its obstacle, frame by frame at a
// fixed step of simulated time, with the time and the phase of the climb, as one gnuplot script
// (the frames are inline data blocks, so the script re-runs alone).
#pragma once

#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plot/SeriesCsv.h"
#include "render/Climb.h"
#include "render/RobotPose.h"

namespace amos::reports {

// At most this many frames (a minute at 25 fps); more is refused: raise the speed, lower the
// frame rate or narrow the span.
constexpr int kMaxAnimationFrames = 1500;

struct AnimationOptions {
  double fps = 10;    // frames per second of playback
  double speed = 1;   // simulated seconds per second of playback
  // The speed is a floor: raised to the smallest whole factor whose frames fit the cap (amos
  // render without --speed), with a notice; otherwise more frames than the cap are refused.
  bool fit_cap = false;
  int width = 800, height = 600;
  double from = std::numeric_limits<double>::quiet_NaN();  // simulated s; NaN: the first row
  double to = std::numeric_limits<double>::quiet_NaN();    // simulated s; NaN: the last row
};

enum class AnimationFormat { kGif, kMp4 };

// Which frames show which rows: frame k shows simulated time t0 + k speed/fps (the last row
// at or before it), for k < round((t1 - t0) fps / speed), at least one frame.
struct FramePlan {
  double t0 = 0, t1 = 0;
  double speed = 1;  // the speed used (AnimationOptions::fit_cap may raise it)
  std::vector<double> times;
  std::vector<std::size_t> rows;
  std::vector<std::string> notices;  // e.g. --to clipped to the trial's end
};
// Throws std::invalid_argument (a usage error: the span or the frame count) with a message
// naming the option.
FramePlan planFrames(const CsvTable& ts, const AnimationOptions& o);

struct Animation {
  std::string script;  // gnuplot: writes `output` (GIF) or frame_00000.png... (MP4)
  std::string output;
  int frames = 0;
  double speed = 1;                  // the speed used (FramePlan::speed)
  std::vector<double> times;         // the simulated time of each frame
  std::vector<std::string> phases;   // the phase of each frame
  std::vector<std::string> notices;
};
// label: the trial as the script names it; summary: its summary.json (null when absent).
// `output`: the GIF's file name, relative to where gnuplot runs (MP4: unused).
Animation makeAnimation(const std::string& label, const nlohmann::json& summary, const CsvTable& ts, const RobotGeometry& g,
                        const ObstacleProfile& profile, const AnimationOptions& o, AnimationFormat f,
                        const std::string& output);

}  // namespace amos::reports
