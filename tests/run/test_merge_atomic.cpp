// `amos merge` is complete or absent (issue 33, class 12): killed at any point (SIGKILL) or
// out of space (RLIMIT_FSIZE), it leaves OUT as it was (absent or empty) and at most a
// temporary beside it, and the same merge then succeeds with the result of an uninterrupted
// one (its temporary removed).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "SameResults.h"

using namespace amos::runtest;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// The two shards of tinyRun, made once.
const std::vector<std::string>& shards() {
  static TempDir dir;
  static std::vector<std::string> s;
  if (s.empty())
    for (int k = 0; k < 2; ++k) {
      s.push_back(dir.path() + "/shard" + std::to_string(k));
      const Result r = runAmos(tinyRun(s.back(), {"--shard", std::to_string(k) + "/2"}));
      EXPECT_EQ(r.exit_code, 0) << r.err;
    }
  return s;
}

std::vector<std::string> mergeArgs(const std::string& out) { return {"merge", out, shards()[0], shards()[1]}; }

// Entries beside out named out.tmp-*.
std::vector<std::string> temporaries(const std::string& out) {
  std::vector<std::string> t;
  const fs::path p(out);
  for (const auto& e : fs::directory_iterator(p.parent_path()))
    if (e.path().filename().string().rfind(p.filename().string() + ".tmp-", 0) == 0) t.push_back(e.path().string());
  return t;
}

// The merge's files as an uninterrupted merge writes them (the merge's time left out).
std::map<std::string, std::string> contents(const std::string& dir) {
  std::map<std::string, std::string> c;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    std::string text = readFile(e.path().string());
    if (rel == "manifest.json") {
      json m = json::parse(text);
      m.erase("merged");
      text = m.dump(2);
    }
    c[rel] = text;
  }
  return c;
}

bool emptyOrAbsent(const std::string& dir) { return !fs::exists(dir) || (fs::is_directory(dir) && fs::is_empty(dir)); }

}  // namespace

TEST(MergeAtomic, KilledOrOutOfSpaceMidwayTheSameMergeThenSucceeds) {
  TempDir t;
  const std::string ref = t.path() + "/reference";
  ASSERT_EQ(runAmos(mergeArgs(ref)).exit_code, 0);
  const auto want = contents(ref);
  ASSERT_TRUE(want.count("records.jsonl") && want.count("manifest.json") && want.count("tables/heatmap.csv"));

  // After an interrupted merge: OUT as it was (or, if the merge had finished, complete), then
  // the same merge again gives the uninterrupted result and removes the temporary.
  int midway = 0;
  auto resume = [&](const std::string& out, const std::string& what) {
    SCOPED_TRACE(what);
    if (!emptyOrAbsent(out)) {
      EXPECT_EQ(contents(out), want) << "a partial merge in OUT";
      return;
    }
    midway += !temporaries(out).empty();
    const Result r = runAmos(mergeArgs(out));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(contents(out), want);
    EXPECT_TRUE(temporaries(out).empty());
  };

  // out of space while records.jsonl is written (the limit is below its size); SIGXFSZ at its
  // default, as under ulimit -f
  SpawnOptions small;
  small.file_size_limit = 1000;
  small.ignore_sigxfsz = false;
  ASSERT_GT(want.at("records.jsonl").size(), 1000u);
  const std::string full = t.path() + "/full";
  const Result r = runAmos(mergeArgs(full), 60, small);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("records.jsonl: write failed: File too large"), std::string::npos) << r.err;
  EXPECT_TRUE(emptyOrAbsent(full));
  EXPECT_TRUE(temporaries(full).empty()) << "the failed merge removes its temporary";
  resume(full, "out of space");

  // SIGKILL after fixed delays (reading, writing, done) ...
  int n = 0;
  for (const int ms : {0, 10, 20, 30, 45, 60, 200}) {
    const std::string out = t.path() + "/killed" + std::to_string(n++);
    const pid_t pid = spawnAmos(mergeArgs(out), out + "_log");
    std::this_thread::sleep_for(std::chrono::milliseconds(ms));
    ::kill(pid, SIGKILL);
    waitAmos(pid, out + "_log", 30);
    resume(out, "SIGKILL after " + std::to_string(ms) + " ms");
  }
  // ... and as soon as the temporary has records.jsonl, has tables/, has manifest.json (again,
  // a few rounds at most, until one kill lands midway: on a loaded machine the merge may
  // outrun the watcher)
  for (int round = 0; round < 8 && (round == 0 || midway == 0); ++round)
  for (const char* file : {"records.jsonl", "tables", "manifest.json"}) {
    const std::string out = t.path() + "/killed" + std::to_string(n++);
    const pid_t pid = spawnAmos(mergeArgs(out), out + "_log");
    waitFor(
        [&] {
          for (const std::string& tmp : temporaries(out))
            if (fs::exists(tmp + "/" + file)) return true;
          return fs::exists(out + "/manifest.json");
        },
        30);
    ::kill(pid, SIGKILL);
    waitAmos(pid, out + "_log", 30);
    resume(out, std::string("SIGKILL at ") + file);
  }
  EXPECT_GT(midway, 0) << "no SIGKILL landed while the merge was being written";

  // one merge into an OUT at a time: while another process holds OUT (as a merge does from
  // its start to its rename), a merge is refused and leaves OUT alone
  const std::string busy = t.path() + "/busy";
  fs::create_directories(busy);
  const int fd = ::open(busy.c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  const Result second = runAmos(mergeArgs(busy), 30);
  EXPECT_EQ(second.exit_code, 1) << second.err;
  EXPECT_NE(second.err.find(busy + " is being written by another process"), std::string::npos) << second.err;
  EXPECT_TRUE(emptyOrAbsent(busy));
  EXPECT_TRUE(temporaries(busy).empty());
  ::close(fd);
  resume(busy, "after the other process");
}
