// Issue 33, class 7: records.jsonl is read line by line (common/LineReader.h), so reading it
// takes memory for one line, not for the file. In-process: the lines against a split of the
// whole text (lines across chunk boundaries, a partial last line, CR), and the memory of
// reading a 128 MiB file in a forked child under RLIMIT_AS.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <new>
#include <string>
#include <vector>

#include "common/LineReader.h"
#include "experiments/ResultsStore.h"

using namespace amos;
namespace fs = std::filesystem;

namespace {

std::string scratchFile(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("amos_line_reader_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

struct Line {
  std::string text;
  long number;
  bool complete;
  bool operator==(const Line& o) const { return text == o.text && number == o.number && complete == o.complete; }
};

std::vector<Line> linesOf(const std::string& path, LinesRead* end = nullptr) {
  std::vector<Line> v;
  const LinesRead r = forEachLine(path, kLineFileLimit, [&](std::string_view l, long n, bool c) {
    v.push_back({std::string(l), n, c});
  });
  if (end) *end = r;
  return v;
}

// The address space in use now (bytes), from /proc/self/statm.
long long addressSpace() {
  long long pages = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%lld", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return pages * ::sysconf(_SC_PAGESIZE);
}

// fn() in a forked child whose address space may grow by at most `extra` bytes: 0 when fn
// returns true, 1 when false, 2 when it ran out of memory.
int underAddressLimit(long long extra, const std::function<bool()>& fn) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const rlim_t lim = static_cast<rlim_t>(addressSpace() + extra);
    const rlimit rl{lim, lim};
    if (::setrlimit(RLIMIT_AS, &rl) != 0) ::_exit(3);
    try {
      ::_exit(fn() ? 0 : 1);
    } catch (const std::bad_alloc&) {
      ::_exit(2);
    } catch (...) {
      ::_exit(4);
    }
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

// AddressSanitizer maps terabytes of shadow memory at start: no RLIMIT_AS can be tested there.
#if defined(__SANITIZE_ADDRESS__)
#define SKIP_UNDER_ASAN() GTEST_SKIP() << "RLIMIT_AS cannot be tested under AddressSanitizer (its shadow memory)"
#else
#define SKIP_UNDER_ASAN() static_cast<void>(0)
#endif

}  // namespace

TEST(LineReader, LinesAcrossChunksArePassedWholeAndAPartialLastLineIsMarked) {
  // Lines of 0 to 200 000 bytes: many end inside a 64 KiB chunk, some span several.
  std::string text;
  std::vector<Line> want;
  for (long i = 1; i <= 60; ++i) {
    const std::string l(static_cast<size_t>((i * i * 57) % 200001), static_cast<char>('a' + i % 26));
    text += l + "\n";
    want.push_back({l, i, true});
  }
  const std::string tail(70000, 'z');  // more than a chunk, without its newline
  const std::string path = scratchFile("chunks", text + tail);
  LinesRead end;
  std::vector<Line> got = linesOf(path, &end);
  want.push_back({tail, 61, false});
  EXPECT_TRUE(got == want) << got.size() << " lines";
  EXPECT_EQ(end.lines, 60);
  EXPECT_EQ(end.bytes, text.size());
  EXPECT_EQ(end.partial, tail.size());

  const std::string whole = scratchFile("whole", "a\r\n\n{}\n");
  got = linesOf(whole, &end);
  EXPECT_TRUE(got == (std::vector<Line>{{"a\r", 1, true}, {"", 2, true}, {"{}", 3, true}}));
  EXPECT_EQ(end.partial, 0u);
  EXPECT_TRUE(linesOf(scratchFile("empty", "")).empty());
  fs::remove(path), fs::remove(whole);
}

// 128 MiB of records (8192 of 16 KiB) read under an address-space allowance of 32 MiB:
// streamed, every record is seen; held whole (readRecords keeps them all), it cannot be.
TEST(LineReader, ALargeRecordsFileIsReadWithBoundedMemory) {
  SKIP_UNDER_ASAN();
  const std::string head = "{\"key\":\"k\",\"outcome\":\"completed\",\"pad\":\"", end = "\"}\n";
  const std::string rec = head + std::string(16384 - head.size() - end.size(), 'x') + end;
  ASSERT_EQ(rec.size(), 16384u);
  const std::string path = scratchFile("large.jsonl", "");
  {
    std::ofstream out(path, std::ios::binary);
    for (int i = 0; i < 8192; ++i) out << rec;
  }
  ASSERT_EQ(fs::file_size(path), 128u << 20);
  const long long allowance = 32ll << 20;
  const int streamed = underAddressLimit(allowance, [&] {
    long n = 0;
    const app::RecordsFile f = app::forEachRecord(path, false, [&](nlohmann::json&& j) { n += j["key"] == "k"; });
    return n == 8192 && f.records.empty() && f.duplicates.size() == 1;
  });
  EXPECT_EQ(streamed, 0) << "2: out of memory while streaming";
  const int whole = underAddressLimit(allowance, [&] { return app::readRecords(path, false).records.size() == 8192; });
  EXPECT_EQ(whole, 2) << "holding every record fits the allowance: it does not show that streaming bounds memory";
  fs::remove(path);
}
