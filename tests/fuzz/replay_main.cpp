// Replays every fuzz target's seed corpus (corpus/<target>/) and every input that once
// made it crash (regressions/<target>/<what-it-was>) through the target's entry point, in
// the normal GoogleTest suite. A failure aborts the process; the output names the file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#define AMOS_FUZZ_TARGET(n)                                              \
  extern "C" int amosFuzzOne_##n(const std::uint8_t*, std::size_t);     \
  extern "C" int amosFuzzInit_##n(int*, char***) __attribute__((weak));
#include "fuzz_targets.inc"
#undef AMOS_FUZZ_TARGET

namespace {
namespace fs = std::filesystem;

struct Target {
  const char* name;
  int (*one)(const std::uint8_t*, std::size_t);
  int (*init)(int*, char***);
};

const Target kTargets[] = {
#define AMOS_FUZZ_TARGET(n) {#n, amosFuzzOne_##n, amosFuzzInit_##n},
#include "fuzz_targets.inc"
#undef AMOS_FUZZ_TARGET
};

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

class Replay : public ::testing::TestWithParam<Target> {};

// Every seed and crash regression of the target runs clean.
TEST_P(Replay, Clean) {
  const Target& t = GetParam();
  if (t.init) t.init(nullptr, nullptr);
  const fs::path root = AMOS_FUZZ_DIR;
  const std::vector<fs::path> seeds = filesIn(root / "corpus" / t.name);
  EXPECT_FALSE(seeds.empty()) << "no seed corpus for " << t.name;
  std::vector<fs::path> all = seeds;
  for (const fs::path& p : filesIn(root / "regressions" / t.name)) all.push_back(p);
  for (const fs::path& p : all) {
    std::cout << "replay " << p.string() << std::endl;  // names the input if it aborts
    std::ifstream in(p, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    t.one(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
}

INSTANTIATE_TEST_SUITE_P(Fuzz, Replay, ::testing::ValuesIn(kTargets),
                         [](const ::testing::TestParamInfo<Target>& i) { return std::string(i.param.name); });

}  // namespace
