// Writing an animation file: the format from the file's extension, gnuplot drawing the frames
// and, for MP4, ffmpeg encoding them; the file appears complete or not at all.
#pragma once

#include <string>

#include "render/Animation.h"

namespace amos::reports {

// .gif (gnuplot alone) or .mp4 (gnuplot and ffmpeg), case-insensitive. Throws
// std::invalid_argument naming the supported extensions (animated SVG is not supported:
// gnuplot's svg terminal draws single images).
AnimationFormat animationFormat(const std::string& path);

struct AnimationTools {
  std::string gnuplot = "gnuplot";
  std::string ffmpeg = "ffmpeg";
};

// Fails early (std::runtime_error, naming the Debian package) when a tool the format needs
// cannot be started.
void checkAnimationTools(AnimationFormat f, const AnimationTools& tools);

// Runs the script in a scratch directory beside `out`, then renames the result onto `out`.
void writeAnimation(const Animation& a, AnimationFormat f, double fps, const std::string& out, const AnimationTools& tools);

}  // namespace amos::reports
