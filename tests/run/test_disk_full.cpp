// A full disk during `amos run` (docs/reliability.md, second round): the append that fails
// is cut back to the last complete record, the run stops with an error naming the file and
// the errno text, nothing temporary is left, and the directory resumes to the results of
// an uninterrupted run. EFBIG through RLIMIT_FSIZE, ENOSPC on a small tmpfs (root only)
// and on /dev/full for stdout.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <filesystem>

#include "SameResults.h"

using namespace amos::runtest;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// After the failed write: whole records, no temporary, an incomplete manifest, the message.
long expectStoppedCleanly(const Result& r, const std::string& out, const std::string& errno_text) {
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.signal, 0);
  EXPECT_NE(r.err.find(out + "/records.jsonl: cannot append a record: " + errno_text), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cut back to its last complete record"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("resume with:"), std::string::npos) << r.err;
  expectCompleteRecords(out);
  expectNoTemporaries(out);
  const json m = json::parse(readFile(out + "/manifest.json"));
  EXPECT_EQ(m["complete"], false);
  const long n = lineCount(out + "/records.jsonl");
  EXPECT_LT(n, 8);
  return n;
}

}  // namespace

TEST(DiskFull, FileSizeLimitStopsTheRunAtAWholeRecord) {
  const std::string& ref = tinyReference();
  const auto records = fs::file_size(ref + "/records.jsonl");
  const auto manifest = fs::file_size(ref + "/manifest.json");
  // records.jsonl outgrows the limit half way; the manifest stays below it
  const long long limit = static_cast<long long>(records / 2);
  ASSERT_LT(manifest + 512, static_cast<uintmax_t>(limit)) << "the experiment's manifest is too large for this test";
  TempDir t;
  const std::string out = t.path() + "/limited";
  SpawnOptions o;
  o.file_size_limit = limit;
  const Result r = runAmos(tinyRun(out), 300, o);
  const long n = expectStoppedCleanly(r, out, "File too large");
  EXPECT_GE(n, 1);
  EXPECT_LE(static_cast<long long>(fs::file_size(out + "/records.jsonl")), limit);
  const Result resumed = runAmos(tinyRun(out, {"--jobs", "2"}));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find(std::to_string(n) + " already done"), std::string::npos) << resumed.err;
  EXPECT_EQ(resumed.err.find("partial last line"), std::string::npos) << "a fragment was left: " << resumed.err;
  expectSameResults(out, ref);
}

// `ulimit -f` in a shell: SIGXFSZ at its default (kill), which amos ignores itself, so the
// write fails with EFBIG and the run stops through its write-error path (issue 33).
TEST(DiskFull, FileSizeLimitWithSigxfszAtItsDefaultIsAWriteError) {
  const std::string& ref = tinyReference();
  TempDir t;
  const std::string out = t.path() + "/ulimit";
  SpawnOptions o;
  o.file_size_limit = static_cast<long long>(fs::file_size(ref + "/records.jsonl") / 2);
  o.ignore_sigxfsz = false;
  const Result r = runAmos(tinyRun(out), 300, o);
  EXPECT_NE(r.signal, SIGXFSZ) << "killed by SIGXFSZ";
  const long n = expectStoppedCleanly(r, out, "File too large");
  const Result resumed = runAmos(tinyRun(out, {"--jobs", "2"}));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find(std::to_string(n) + " already done"), std::string::npos) << resumed.err;
  expectSameResults(out, ref);
}

TEST(DiskFull, SmallTmpfsStopsTheRunAtAWholeRecord) {
  const std::string& ref = tinyReference();
  TempDir t;
  const std::string mnt = t.path() + "/mnt";
  fs::create_directories(mnt);
  // 3 pages: the lock file, the manifest, one page of records (about half of them); the
  // manifest at the stop cannot be written either, so the one of the session's start stays
  ASSERT_GT(fs::file_size(ref + "/records.jsonl"), 6000u) << "the records fit in one page: the test needs more";
  const std::string opts = "size=" + std::to_string(3 * ::sysconf(_SC_PAGESIZE));
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, opts.c_str()) != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << ")";
  struct Unmount {
    std::string p;
    ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
  } unmount{mnt};
  const std::string out = mnt + "/full";
  const Result r = runAmos(tinyRun(out), 300);
  const long n = expectStoppedCleanly(r, out, "No space left on device");
  // space again: the same directory resumes
  ASSERT_EQ(::mount("tmpfs", mnt.c_str(), "tmpfs", MS_REMOUNT, "size=4m"), 0) << std::strerror(errno);
  const Result resumed = runAmos(tinyRun(out, {"--jobs", "2"}));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find(std::to_string(n) + " already done"), std::string::npos) << resumed.err;
  expectSameResults(out, ref);
}

TEST(DiskFull, StdoutOnAFullDeviceIsAnError) {
  TempDir t;
  SpawnOptions o;
  o.stdout_path = "/dev/full";
  const std::vector<std::vector<std::string>> commands = {
      {"run", "heatmap", "--quick", "--rho1", "0.1", "--list"},
      {"trial", "--time-limit", "0.2", "--energy-resolution", "period", "--json"},
      {"--version"},
      {"--help"},
  };
  for (const auto& c : commands) {
    const Result r = runAmos(c, 120, o);
    EXPECT_EQ(r.exit_code, 1) << c[0] << ": " << r.err;
    EXPECT_NE(r.err.find("amos: error: cannot write the output to stdout: No space left on device"), std::string::npos)
        << c[0] << ": " << r.err;
  }
}
