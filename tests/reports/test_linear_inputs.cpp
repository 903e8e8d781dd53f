// Issue 33, class 9: many inputs cost linear time (32 000 duplicated list entries took 124 s:
// a note per repeat, and every file of the bundle scanned once per input path), and a stop
// signal while the inputs are read is acted on promptly.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "common/StopFlag.h"
#include "reports/Inputs.h"
#include "reports/PathNames.h"

namespace fs = std::filesystem;
using namespace amos::reports;

namespace {

struct Scratch {
  fs::path path;
  Scratch() {
    std::string t = (fs::temp_directory_path() / "amos-linear-test-XXXXXX").string();
    path = mkdtemp(t.data());
  }
  ~Scratch() { fs::remove_all(path); }
};

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

fs::path resultsDir(const fs::path& root, const std::string& name, long records, std::size_t pad = 0) {
  const fs::path d = root / name;
  fs::create_directories(d);
  std::ofstream(d / "manifest.json") << nlohmann::json{{"experiment", "weights"}, {"config_hash", "x"}}.dump();
  std::ofstream out(d / "records.jsonl");
  for (long k = 0; k < records; ++k)
    out << nlohmann::json{{"key", "k" + std::to_string(k)}, {"experiment", "weights"}, {"kind", "learn"}, {"rho1", 0.1},
                          {"pad", std::string(pad, 'x')}, {"params", {{"h_m", 0.05}, {"c", 0.03}, {"gait", "wave"}}}}
               .dump()
        << "\n";
  return d;
}

}  // namespace

TEST(LinearInputs, ADirectoryGiven32000TimesIsReadOnceWithOneNote) {
  Scratch s;
  const std::string d = resultsDir(s.path, "res", 3).string();
  const std::vector<std::string> paths(32000, d);
  const auto t0 = std::chrono::steady_clock::now();
  const Inputs in = readInputs(paths);
  EXPECT_LT(since(t0), 10.0);
  EXPECT_EQ(in.results.size(), 1u);
  ASSERT_EQ(in.notes.size(), 1u);
  EXPECT_EQ(in.notes[0], d + ": the same directory as " + d + "; read once (given 31999 more times)");
}

TEST(LinearInputs, PathNamesAreLinearAndReplaceWholeComponentsOnly) {
  std::vector<std::string> inputs;
  for (int k = 0; k < 32000; ++k) inputs.push_back("/data/study/run" + std::to_string(k));
  const PathNames names(inputs);
  std::string page;
  for (int k = 0; k < 4000; ++k) page += "<p>input /data/study/run" + std::to_string(k * 8) + " and /data/study/run" + std::to_string(k) + "x</p>\n";
  const auto t0 = std::chrono::steady_clock::now();
  const std::string out = names.text(page);
  EXPECT_LT(since(t0), 5.0);
  EXPECT_NE(out.find("<p>input run0 and run0x</p>"), std::string::npos) << out.substr(0, 200);  // run0x: not an input, its file name
  EXPECT_NE(out.find("<p>input run8 and run1x</p>"), std::string::npos);
  EXPECT_EQ(out.find("/data/"), std::string::npos);
  // Relative inputs are shown as given; a longer input wins over its parent.
  const PathNames rel({"res", "res/sub"});
  const std::string cwd = fs::current_path().string();
  EXPECT_EQ(rel.text("see " + cwd + "/res/sub/x.json and " + cwd + "/res, not " + cwd + "/results"),
            "see res/sub/x.json and res, not results");
}

TEST(LinearInputs, AStopSignalWhileRecordsAreReadIsActedOnPromptly) {
  Scratch s;
  const std::string d = resultsDir(s.path, "big", 60000, 1500).string();  // about 100 MB
  std::thread stopper([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    amos::stopRequested().store(true);
  });
  const auto t0 = std::chrono::steady_clock::now();
  double stoppedAfter = -1;
  try {
    readInputs({d});
    ADD_FAILURE() << "read to the end despite the stop (" << since(t0) << " s)";
  } catch (const amos::Interrupted& e) {
    stoppedAfter = since(t0);
    EXPECT_NE(std::string(e.what()).find("records.jsonl: reading"), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << e.what();
  }
  stopper.join();
  amos::stopRequested().store(false);
  EXPECT_GT(stoppedAfter, 0.25);
  // The reader looks at the flag every 4096 lines (6 MB here); the bound is loose because CI runs
  // this beside other tests on 2 cores: what it must show is a stop long before the end.
  EXPECT_LT(stoppedAfter, 4.0) << "the stop came at 0.3 s";
}
