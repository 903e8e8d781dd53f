// Resource exhaustion (docs/reliability.md, class 7): worker threads the system refuses
// (RLIMIT_NPROC) and allocations that fail (RLIMIT_AS). The child runs as a uid of its own:
// root is not bound by RLIMIT_NPROC, and a uid that owns no other process makes the count of
// threads exact (nobody's may be shared with daemons or other tests).
#include <gtest/gtest.h>
#include <pwd.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <map>
#include <stdexcept>

#include "SameResults.h"

using namespace amos::runtest;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// A uid with no passwd entry (so no process of a real user or daemon), from the pid.
long long privateUid() {
  for (long long u = 2000000 + ::getpid() % 100000;; ++u)
    if (!::getpwuid(static_cast<uid_t>(u))) return u;
}

void chownTree(const std::string& dir, long long uid) {
  const auto id = static_cast<uid_t>(uid);
  ASSERT_EQ(::chown(dir.c_str(), id, id), 0) << dir;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    ASSERT_EQ(::lchown(e.path().c_str(), id, id), 0) << e.path();
}

// A scratch directory that the other uid can reach: the suite's $TMPDIR is root's alone.
class SharedDir {
 public:
  SharedDir() {
    std::string tmpl = "/tmp/amos_resources_XXXXXX";
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    p_ = tmpl;
  }
  ~SharedDir() {
    std::error_code ec;
    fs::remove_all(p_, ec);
  }
  const std::string& path() const { return p_; }

 private:
  std::string p_;
};

// The child as privateUid() with at most `nproc` processes and threads for that uid.
SpawnOptions limitedThreads(long long nproc) {
  SpawnOptions o;
  o.uid = privateUid();
  o.nproc_limit = nproc;
  return o;
}

#define SKIP_UNLESS_ROOT() \
  if (::geteuid() != 0) GTEST_SKIP() << "needs root: RLIMIT_NPROC is tested as another uid (setuid)"

// AddressSanitizer maps terabytes of shadow memory at start: no RLIMIT_AS can be tested there.
#if defined(__SANITIZE_ADDRESS__)
#define SKIP_UNDER_ASAN() GTEST_SKIP() << "RLIMIT_AS cannot be tested under AddressSanitizer (its shadow memory)"
#else
#define SKIP_UNDER_ASAN() static_cast<void>(0)
#endif

#define SKIP_IF_SETUID_REFUSED(r) \
  if ((r).exit_code == 125) GTEST_SKIP() << "the child could not take uid " << privateUid()

// The other uid must reach the amos binary and the data: every directory above them must be
// searchable by others (a checkout under a 0700 directory, as mktemp -d makes, is not).
std::string unreachableByOthers() {
  for (const std::string& p : {std::string(AMOS_EXE), std::string(AMOS_DATA_DIR)})
    for (fs::path d = fs::path(p).parent_path(); !d.empty() && d != d.root_path(); d = d.parent_path()) {
      std::error_code ec;
      const auto perms = fs::status(d, ec).permissions();
      if (ec || (perms & fs::perms::others_exec) == fs::perms::none) return d.string();
    }
  return "";
}

#define SKIP_UNLESS_REACHABLE()                                                                   \
  if (const std::string d = unreachableByOthers(); !d.empty())                                    \
  GTEST_SKIP() << "another uid cannot reach the amos binary or its data: " << d                   \
               << " is not searchable by others"

}  // namespace

// Room for the main thread and 2 workers of 8: the run goes on with 2, says so, and gives
// the results of an uninterrupted run (they do not depend on the jobs).
TEST(Resources, RefusedWorkerThreadsRunOnFewerJobs) {
  SKIP_UNLESS_ROOT();
  SKIP_UNLESS_REACHABLE();
  const std::string& ref = tinyReference();
  SharedDir t;
  chownTree(t.path(), privateUid());
  const std::string out = t.path() + "/fewer";
  const Result r = runAmos(tinyRun(out, {"--jobs", "8"}), 300, limitedThreads(3));
  SKIP_IF_SETUID_REFUSED(r);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("amos run: warning: cannot start worker thread 3 of 8: Resource temporarily unavailable; "
                       "running on 2 jobs instead of 8"),
            std::string::npos)
      << r.err;
  const json m = json::parse(readFile(out + "/manifest.json"));
  EXPECT_EQ(m["complete"], true);
  EXPECT_EQ(m["sessions"].back()["jobs"], 2);
  EXPECT_EQ(m["sessions"].back()["jobs_requested"], 8);
  expectSameResults(out, ref);
}

// No thread at all: the run stops as after a failed write (exit 1, the records already
// written untouched, the manifest incomplete, the resume command), and resumes to the
// uninterrupted results once threads are available.
TEST(Resources, NoWorkerThreadStopsTheRunKeepingItsRecords) {
  SKIP_UNLESS_ROOT();
  SKIP_UNLESS_REACHABLE();
  const std::string& ref = tinyReference();
  SharedDir t;
  const std::string out = t.path() + "/none";
  SpawnOptions half;  // a first session that records some runs (stopped by a file-size limit)
  half.file_size_limit = static_cast<long long>(fs::file_size(ref + "/records.jsonl") / 2);
  const Result first = runAmos(tinyRun(out), 300, half);
  ASSERT_EQ(first.exit_code, 1) << first.err;
  const long n = lineCount(out + "/records.jsonl");
  ASSERT_GE(n, 1);
  ASSERT_LT(n, 8);
  const std::string before = readFile(out + "/records.jsonl");
  chownTree(t.path(), privateUid());

  const Result r = runAmos(tinyRun(out, {"--jobs", "8"}), 300, limitedThreads(1));
  SKIP_IF_SETUID_REFUSED(r);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.signal, 0);
  const std::string pending = std::to_string(8 - n);  // --jobs is capped at the runs to do
  EXPECT_NE(r.err.find("amos run: error: cannot start worker thread 1 of " + pending +
                       ": Resource temporarily unavailable (no worker could start"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("stopped by a worker thread that could not start: " + std::to_string(n) + "/8 runs recorded in " + out +
                       " (no run was started)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("resume with:"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << r.err;
  EXPECT_EQ(readFile(out + "/records.jsonl"), before);
  expectNoTemporaries(out);
  const json m = json::parse(readFile(out + "/manifest.json"));
  EXPECT_EQ(m["complete"], false);
  EXPECT_EQ(m["records"], n);
  EXPECT_EQ(m["sessions"].back()["stopped"].get<std::string>().rfind("thread error: cannot start worker thread 1 of " + pending, 0), 0u)
      << m["sessions"].back();

  const Result resumed = runAmos(tinyRun(out, {"--jobs", "2"}));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find(std::to_string(n) + " already done"), std::string::npos) << resumed.err;
  expectSameResults(out, ref);
}

// The emulator's model thread refused: exit 1 naming it, before the device is announced on
// stdout, and its link is removed.
TEST(Resources, EmulatorWithoutItsModelThreadEndsCleanly) {
  SKIP_UNLESS_ROOT();
  SKIP_UNLESS_REACHABLE();
  SharedDir t;
  chownTree(t.path(), privateUid());
  const std::string link = t.path() + "/ttyAMOS";
  const Result r = runAmos({"emulate", "--link", link}, 60, limitedThreads(1));
  SKIP_IF_SETUID_REFUSED(r);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("amos emulate: error: cannot start the model thread: Resource temporarily unavailable"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "") << "the device was announced";
  std::error_code ec;
  EXPECT_FALSE(fs::exists(fs::symlink_status(link, ec))) << "the link is left behind";
}

// Out of memory (RLIMIT_AS of 64 MiB: amos starts, but 30 MB of records held as JSON do not
// fit): a one-line error and exit 1, never std::terminate (nlohmann::json allocates while it
// destroys, app/MemoryReserve.h); nothing half written. Streamed, the same records fit.
TEST(Resources, OutOfMemoryIsAnErrorNotAnAbort) {
  SKIP_UNDER_ASAN();
  const std::string& ref = tinyReference();
  TempDir t;
  const std::string big = t.path() + "/big";
  fs::copy(ref, big, fs::copy_options::recursive);
  const std::string lines = readFile(ref + "/records.jsonl");
  std::string text;
  while (text.size() < (30u << 20)) text += lines;  // the same 8 records again and again
  writeFile(big + "/records.jsonl", text);
  SpawnOptions small;
  small.address_space_limit = 64ll << 20;
  auto expectOutOfMemory = [](const Result& r, const std::string& cmd) {
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_EQ(r.signal, 0) << r.err;
    EXPECT_NE(r.err.find("amos " + cmd + ": error: out of memory (std::bad_alloc): the address-space limit (ulimit -v) or "
                         "the machine's memory is exhausted"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << r.err;
  };

  const Result report = runAmos({"report", big, "--out", t.path() + "/bundle"}, 300, small);
  expectOutOfMemory(report, "report");
  std::vector<std::string> entries;
  for (const auto& e : fs::directory_iterator(t.path())) entries.push_back(e.path().filename().string());
  EXPECT_EQ(entries, std::vector<std::string>{"big"}) << "a bundle or its temporary was left";

  const Result list = runAmos(tinyRun(big, {"--list"}), 300, small);  // checks every record, streamed
  EXPECT_EQ(list.exit_code, 0) << list.err;

  const Result run = runAmos(tinyRun(big), 300, small);  // its tables need every record at once
  expectOutOfMemory(run, "run");
  EXPECT_EQ(readFile(big + "/records.jsonl"), text);
  expectNoTemporaries(big);
}

// Address-space limits from too small to enough (54 to 68 MiB here: no room for a worker's stack,
// out of memory in a run, at the end, enough), 2 MiB apart: the tiny run ends with its
// results or with a message and exit 1 (no worker thread, out of memory in a run, at the end,
// or where it could not be handled), never a signal; records.jsonl holds whole records.
TEST(Resources, EveryAddressSpaceLimitEndsWithResultsOrAMessage) {
  SKIP_UNDER_ASAN();
  TempDir t;
  std::map<std::string, int> seen;
  for (long long mib = 54; mib <= 68; mib += 2) {
    const std::string out = t.path() + "/as" + std::to_string(mib);
    SpawnOptions o;
    o.address_space_limit = mib << 20;
    const Result r = runAmos(tinyRun(out, {"--jobs", "1"}), 300, o);
    std::string kind = "?";
    if (r.exit_code == 0) kind = "results";
    else if (r.exit_code == 127) kind = "not started";  // the dynamic loader: too small for the libraries
    else if (r.err.find("cannot start worker thread 1 of 1") != std::string::npos) kind = "no worker";
    else if (r.err.find("out of memory (std::bad_alloc) in run ") != std::string::npos) kind = "in a run";
    else if (r.err.find("where it could not be handled") != std::string::npos) kind = "unhandled";
    else if (r.err.find(": error: out of memory (std::bad_alloc)") != std::string::npos) kind = "out of memory";
    ++seen[kind];
    EXPECT_EQ(r.signal, 0) << mib << " MiB: " << r.err;
    EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << mib << " MiB: " << r.err;
    EXPECT_NE(kind, "?") << mib << " MiB: exit " << r.exit_code << ": " << r.err;
    if (kind != "not started" && kind != "results") {
      EXPECT_EQ(r.exit_code, 1) << mib << " MiB: " << r.err;
    }
    if (fs::exists(out)) expectCompleteRecords(out);
  }
  std::string summary;
  for (const auto& [k, n] : seen) summary += k + ": " + std::to_string(n) + "; ";
  std::cerr << "limits 54..68 MiB: " << summary << "\n";
  EXPECT_EQ(seen.count("results"), 1u) << summary << "(the sweep must reach a limit the run fits in)";
  EXPECT_GT(seen.size() - seen.count("results") - seen.count("not started"), 0u) << summary << "(and one it does not)";
}
