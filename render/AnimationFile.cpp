#include "render/AnimationFile.h"

#include <stdlib.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "plot/Gnuplot.h"
#include "plot/Program.h"

namespace amos::reports {
namespace fs = std::filesystem;
namespace {

const char* kGnuplotHint = "Debian: apt-get install gnuplot-nox";
const char* kFfmpegHint = "Debian: apt-get install ffmpeg; or write a .gif, which needs only gnuplot";

// Removes the scratch directory however the rendering ends.
struct Scratch {
  fs::path dir;
  explicit Scratch(const fs::path& out) {
    std::string t = (out.parent_path() / ("." + out.filename().string() + ".tmp-XXXXXX")).string();
    if (!mkdtemp(t.data())) throw std::runtime_error(out.string() + ": cannot make a scratch directory beside it");
    dir = t;
  }
  ~Scratch() {
    std::error_code ec;
    try {  // remove_all allocates; a destructor must not throw (std::terminate)
      fs::remove_all(dir, ec);
    } catch (...) {
    }
  }
};

}  // namespace

AnimationFormat animationFormat(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".gif") return AnimationFormat::kGif;
  if (ext == ".mp4") return AnimationFormat::kMp4;
  if (ext == ".svg")
    throw std::invalid_argument("'" + path + "': animated SVG is not supported (gnuplot draws single SVG images); use .gif or .mp4");
  throw std::invalid_argument("'" + path + "': unknown animation format '" + ext + "'; use .gif (gnuplot) or .mp4 (gnuplot and ffmpeg)");
}

void checkAnimationTools(AnimationFormat f, const AnimationTools& tools) {
  if (const std::string p = programProblem(tools.gnuplot, kGnuplotHint); !p.empty()) throw std::runtime_error(p);
  if (f == AnimationFormat::kMp4)
    if (const std::string p = programProblem(tools.ffmpeg, kFfmpegHint); !p.empty()) throw std::runtime_error(p);
}

void writeAnimation(const Animation& a, AnimationFormat f, double fps, const std::string& out, const AnimationTools& tools) {
  checkAnimationTools(f, tools);
  const fs::path target = fs::absolute(out);
  if (!fs::is_directory(target.parent_path()))
    throw std::runtime_error(out + ": directory " + target.parent_path().string() + " does not exist");
  Scratch tmp(target);
  {
    std::ofstream s(tmp.dir / "render.gp", std::ios::binary);
    s << a.script;
    if (!s) throw std::runtime_error((tmp.dir / "render.gp").string() + ": cannot write");
  }
  runGnuplot(tools.gnuplot, tmp.dir.string(), "render.gp");
  fs::path result = tmp.dir / a.output;
  if (f == AnimationFormat::kMp4) {
    result = tmp.dir / "out.mp4";
    // Even sizes for yuv420p; one thread and bitexact flags so the same frames give the same bytes.
    runProgram({tools.ffmpeg, "-hide_banner", "-loglevel", "error", "-y", "-framerate", num(fps), "-i", "frame_%05d.png", "-vf",
                "scale=trunc(iw/2)*2:trunc(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-threads", "1", "-fflags",
                "+bitexact", "-flags:v", "+bitexact", "-map_metadata", "-1", "out.mp4"},
               tmp.dir.string(), kFfmpegHint);
  }
  if (!fs::is_regular_file(result) || fs::file_size(result) == 0)
    throw std::runtime_error("the renderer wrote no " + result.filename().string() + " in " + tmp.dir.string());
  fs::rename(result, target);
}

}  // namespace amos::reports
