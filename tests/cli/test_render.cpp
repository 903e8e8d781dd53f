// amos render end to end: a 3 s trial against a step 12.5 cm ahead (approach, then lean), rendered through the built binary; the
// GIF's frames are counted by walking its blocks (and by ffprobe where it is installed).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/Subprocess.h"

namespace amos::clitest {
namespace {

// Images in a GIF (GIF89a block structure), -1 when the file is not a well-formed GIF.
int gifFrames(const std::string& d) {
  if (d.size() < 13 || (d.compare(0, 6, "GIF89a") != 0 && d.compare(0, 6, "GIF87a") != 0)) return -1;
  std::size_t p = 13;
  auto table = [&](unsigned char packed) {
    if (packed & 0x80) p += 3u * (1u << ((packed & 7) + 1));
  };
  auto subBlocks = [&]() {
    while (p < d.size() && d[p] != 0) p += 1 + static_cast<unsigned char>(d[p]);
    ++p;  // the terminator
  };
  table(static_cast<unsigned char>(d[10]));
  int frames = 0;
  while (p < d.size()) {
    const unsigned char b = static_cast<unsigned char>(d[p++]);
    if (b == 0x3B) return p == d.size() ? frames : -1;  // trailer, nothing after it
    if (b == 0x21) {                                    // extension: label, sub-blocks
      ++p;
      subBlocks();
    } else if (b == 0x2C) {  // image: descriptor, local table, LZW code size, data
      if (p + 9 > d.size()) return -1;
      table(static_cast<unsigned char>(d[p + 8]));
      p += 9 + 1;
      subBlocks();
      ++frames;
    } else {
      return -1;
    }
  }
  return -1;  // no trailer
}

bool haveTool(const char* name) { return std::system((std::string("command -v ") + name + " > /dev/null 2>&1").c_str()) == 0; }

int ffprobeFrames(const std::string& file) {
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 '" +
                          file + "'";
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) return -1;
  char buf[64] = {0};
  const bool ok = std::fgets(buf, sizeof buf, f) != nullptr;
  pclose(f);
  return ok ? std::atoi(buf) : -1;
}

// ffprobe's key=value lines for the first video stream (codec, pixel format, size, frames read).
std::string ffprobeStream(const std::string& file) {
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                          "stream=codec_name,pix_fmt,width,height,nb_read_frames -of default=noprint_wrappers=1 '" +
                          file + "'";
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) return "";
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f)) out += buf;
  pclose(f);
  return out;
}

// The simulated span of a time series: first and last time_s.
std::pair<double, double> span(const std::string& csv) {
  std::istringstream in(readFile(csv));
  std::string line, first, last;
  std::getline(in, line);
  while (std::getline(in, line))
    if (!line.empty()) (first.empty() ? first : last) = line;
  return {std::atof(first.c_str()), std::atof(last.c_str())};
}

class Render : public ::testing::Test {
 public:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    const RunResult r = runAmos({"trial", "--obstacle", "step:h=0.04,d=0.125", "--rho1", "1", "--time-limit", "3", "--out",
                                 trial()},
                                240.0);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { delete dir_; }
  static std::string trial() { return dir_->path() + "/trial"; }
  static std::string path(const std::string& name) { return dir_->path() + "/" + name; }

 private:
  static TempDir* dir_;
};
TempDir* Render::dir_ = nullptr;

TEST_F(Render, FramesAreDurationTimesFpsOverSpeedAndTheGifPlays) {
  const auto [t0, t1] = span(trial() + "/timeseries.csv");
  ASSERT_GT(t1 - t0, 2.5);
  struct Case {
    std::vector<std::string> opts;
    long frames;
  };
  const std::vector<Case> cases = {
      {{}, std::lround((t1 - t0) * 10)},                                           // defaults: 10 fps, speed 1
      {{"--fps", "5", "--speed", "2", "--from", "0.5", "--to", "2.5"}, 5},         // 2 s x 5 / 2
      {{"--fps", "20", "--speed", "0.5", "--from", "1", "--to", "1.5", "--size", "320x240"}, 20},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"render", trial(), "--out", path("a.gif")};
    args.insert(args.end(), c.opts.begin(), c.opts.end());
    const RunResult r = runAmos(args, 240.0);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find(std::to_string(c.frames) + " frames"), std::string::npos) << r.out;
    if (c.opts.empty()) {  // 12.5 cm before the face at the start, 12 cm a little later
      EXPECT_NE(r.out.find("phases: approach from 0.00 s, front_legs_on from"), std::string::npos) << r.out;
    }
    const std::string gif = readFile(path("a.gif"));
    EXPECT_EQ(gifFrames(gif), c.frames);
    if (haveTool("ffprobe")) {
      EXPECT_EQ(ffprobeFrames(path("a.gif")), c.frames);
    }
  }
  // --size is the GIF's logical screen (little-endian width, height at bytes 6..9).
  const std::string gif = readFile(path("a.gif"));
  EXPECT_EQ(static_cast<unsigned char>(gif[6]) + 256 * static_cast<unsigned char>(gif[7]), 320);
  EXPECT_EQ(static_cast<unsigned char>(gif[8]) + 256 * static_cast<unsigned char>(gif[9]), 240);
}

TEST_F(Render, SameInputGivesTheSameBytesAndNoScratchIsLeft) {
  for (const char* name : {"x.gif", "y.gif"}) {
    const RunResult r = runAmos({"render", trial(), "--out", path(name), "--fps", "4", "--size", "400x300"}, 240.0);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_EQ(readFile(path("x.gif")), readFile(path("y.gif")));
  for (const std::string& f : listFiles(path("")))
    EXPECT_EQ(f.find(".tmp-"), std::string::npos) << f;
}

// Issue 33, class 15: a tool given as a relative path is the caller's (gnuplot runs in a
// scratch directory, where ./wrap.sh names nothing); a tool that cannot start says why, and
// a tool's own exit 127 is its failure, not "not installed".
TEST_F(Render, ToolsAreFoundFromTheCallersDirectoryAndTheirFailuresNamed) {
  if (!haveTool("gnuplot")) GTEST_SKIP() << "gnuplot is not installed";
  const std::string cwd = path("tools");
  std::filesystem::create_directories(cwd);
  writeFile(cwd + "/wrap.sh", "#!/bin/sh\nexec gnuplot \"$@\"\n");
  writeFile(cwd + "/plain.sh", "#!/bin/sh\nexec gnuplot \"$@\"\n");
  writeFile(cwd + "/exits127.sh", "#!/bin/sh\necho 'inner: command not found' >&2\nexit 127\n");
  std::filesystem::permissions(cwd + "/wrap.sh", std::filesystem::perms::owner_all);
  std::filesystem::permissions(cwd + "/exits127.sh", std::filesystem::perms::owner_all);
  const std::vector<std::string> base = {"render", trial(), "--out", cwd + "/w.gif", "--fps", "2", "--to", "1", "--size", "320x240"};
  auto with = [&](const std::string& gnuplot) {
    std::vector<std::string> a = base;
    a.insert(a.end(), {"--gnuplot", gnuplot});
    return runAmos(a, 240.0, cwd);
  };
  const RunResult ok = with("./wrap.sh");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(exists(cwd + "/w.gif"));
  const RunResult plain = with("./plain.sh");
  EXPECT_EQ(plain.exit_code, 1);
  EXPECT_NE(plain.err.find("cannot run './plain.sh': not executable"), std::string::npos) << plain.err;
  const RunResult none = with("./none.sh");
  EXPECT_NE(none.err.find("cannot run './none.sh': No such file or directory"), std::string::npos) << none.err;
  const RunResult inner = with("./exits127.sh");
  EXPECT_EQ(inner.exit_code, 1);
  EXPECT_NE(inner.err.find("failed"), std::string::npos) << inner.err;
  EXPECT_NE(inner.err.find("inner: command not found"), std::string::npos) << inner.err;
  EXPECT_EQ(inner.err.find("not installed"), std::string::npos) << inner.err;
}

TEST_F(Render, Mp4NeedsFfmpeg) {
  const RunResult missing = runAmos({"render", trial(), "--out", path("m.mp4"), "--ffmpeg", path("no-ffmpeg")}, 60.0);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("cannot run '" + path("no-ffmpeg") + "': No such file or directory"), std::string::npos)
      << missing.err;
  const RunResult absent = runAmos({"render", trial(), "--out", path("m.mp4"), "--ffmpeg", "amos-no-such-ffmpeg"}, 60.0);
  EXPECT_NE(absent.err.find("cannot run 'amos-no-such-ffmpeg': not found in PATH (not installed? Debian: apt-get install ffmpeg"),
            std::string::npos)
      << absent.err;
  EXPECT_FALSE(exists(path("m.mp4")));
}

// The MP4 path end to end, read back by ffprobe: H.264 in yuv420p, the size rounded down to
// even numbers, one frame per planned frame. CI installs ffmpeg (.ci/run); a user's default
// install does not (scripts/install-deps.sh), so the test skips there.
TEST_F(Render, Mp4IsH264ThatFfprobeReads) {
  for (const char* tool : {"ffmpeg", "ffprobe"})
    if (!haveTool(tool)) GTEST_SKIP() << tool << " is not installed (Debian ffmpeg; CI installs it): MP4 not exercised";
  const RunResult r =
      runAmos({"render", trial(), "--out", path("x.mp4"), "--fps", "10", "--to", "2", "--size", "321x241"}, 240.0);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto [t0, t1] = span(trial() + "/timeseries.csv");
  (void)t1;
  const long frames = std::lround((2 - t0) * 10);
  EXPECT_NE(r.out.find(std::to_string(frames) + " frames"), std::string::npos) << r.out;
  const std::string probe = ffprobeStream(path("x.mp4"));
  for (const std::string& want : {std::string("codec_name=h264"), std::string("pix_fmt=yuv420p"), std::string("width=320"),
                                  std::string("height=240"), "nb_read_frames=" + std::to_string(frames)})
    EXPECT_NE(probe.find(want + "\n"), std::string::npos) << want << " in:\n" << probe;
}

TEST_F(Render, MissingOrBadTimeSeriesNamesTheFile) {
  const std::string empty = path("empty"), bad = path("bad"), cols = path("cols");
  for (const std::string& d : {empty, bad, cols}) std::filesystem::create_directories(d);
  writeFile(empty + "/summary.json", "{\"obstacle\": \"none\"}\n");
  RunResult r = runAmos({"render", empty, "--out", path("e.gif")}, 60.0);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(empty + "/timeseries.csv"), std::string::npos) << r.err;
  writeFile(bad + "/timeseries.csv", "time_s,rear_x\n0.1,1\n0.2,oops\n");
  r = runAmos({"render", bad, "--out", path("b.gif")}, 60.0);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(bad + "/timeseries.csv:3"), std::string::npos) << r.err;
  writeFile(cols + "/timeseries.csv", "time_s,x\n0.1,1\n0.2,2\n");
  r = runAmos({"render", cols, "--out", path("c.gif")}, 60.0);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(cols + "/timeseries.csv"), std::string::npos) << r.err;
  for (const char* f : {"e.gif", "b.gif", "c.gif"}) EXPECT_FALSE(exists(path(f))) << f;
}

TEST_F(Render, SpanAndFrameCapAreUsageErrors) {
  RunResult r = runAmos({"render", trial(), "--out", path("s.gif"), "--from", "50"}, 60.0);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--from 50 is at or past the end of the trial"), std::string::npos) << r.err;
  r = runAmos({"render", trial(), "--out", path("s.gif"), "--fps", "50", "--speed", "0.01"}, 60.0);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("exceed the cap of 1500"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(path("s.gif")));
}

TEST_F(Render, TheBundleAnimatesItsClimbingTrial) {
  const RunResult r = runAmos({"report", trial(), "--out", path("bundle")}, 300.0);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string gif = readFile(path("bundle/figures/climb_animation.gif"));
  const auto [t0, t1] = span(trial() + "/timeseries.csv");
  EXPECT_EQ(gifFrames(gif), std::lround((t1 - t0) * 10));
  EXPECT_TRUE(exists(path("bundle/figures/climb_animation.gp")));
  EXPECT_NE(readFile(path("bundle/index.html")).find("<img src=\"figures/climb_animation.gif\""), std::string::npos);
  EXPECT_NE(readFile(path("bundle/README.md")).find("(figures/climb_animation.gif)"), std::string::npos);
}

}  // namespace
}  // namespace amos::clitest
