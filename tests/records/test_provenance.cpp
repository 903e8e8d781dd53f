// Provenance (issue #34): a -dirty build is refused under the repository's results/ and only
// there, and recorded paths are relative to their directory and read back from it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/DataDir.h"
#include "common/Provenance.h"
#include "records/RelativePaths.h"

namespace fs = std::filesystem;

TEST(Provenance, DirtyBuildRefusedUnderResultsOnly) {
  const std::string results = amos::repositoryResultsDir();
  EXPECT_EQ(fs::path(results).filename(), "results");
  const std::string inside = results + "/study/report", outside = fs::temp_directory_path().string() + "/amos-x";
  const std::string why = amos::dirtyRefusal("report", "abc123-dirty", inside, results);
  EXPECT_NE(why.find("--allow-dirty"), std::string::npos) << why;
  EXPECT_NE(why.find("uncommitted"), std::string::npos) << why;
  EXPECT_EQ(amos::dirtyRefusal("report", "abc123", inside, results), "");         // a clean build may
  EXPECT_EQ(amos::dirtyRefusal("report", "abc123-dirty", outside, results), "");  // elsewhere it may
  // "results/../x" is not under results/, "results/./x" is.
  EXPECT_EQ(amos::dirtyRefusal("run", "a-dirty", results + "/../out", results), "");
  EXPECT_NE(amos::dirtyRefusal("run", "a-dirty", results + "/./x", results), "");
  EXPECT_TRUE(amos::isDirtyCommit("45666bd-dirty"));
  EXPECT_FALSE(amos::isDirtyCommit("45666bd"));
  EXPECT_FALSE(amos::isDirtyCommit("unknown"));
}

TEST(Provenance, PathsRelativeToTheirDirectoryAndReadBack) {
  const fs::path tmp = fs::temp_directory_path() / ("amos-provenance-" + std::to_string(::getpid()));
  fs::create_directories(tmp / "out" / "weights");
  std::ofstream(tmp / "out" / "weights" / "weights.json") << "{}";
  const std::string dir = (tmp / "out" / "heatmap").string(), table = (tmp / "out" / "weights" / "weights.json").string();
  nlohmann::json m = {{"command", {"amos", "run", "heatmap", "--weights", table, "--out", dir}},
                      {"rho1_source", table + " at h = 0.08 m, c = 0.03"},
                      {"description", amos::dataDir() + "/amos2.json"},
                      {"seeds", {{"rule", "FNV-1a(\"SEED/EXPERIMENT/KEY\")"}}},
                      {"shard", "0/2"}};
  amos::records::relativizePaths(m, dir);
  EXPECT_EQ(m["command"][4], "../weights/weights.json");
  EXPECT_EQ(m["command"][6], ".");
  EXPECT_EQ(m["rho1_source"], "../weights/weights.json at h = 0.08 m, c = 0.03");
  EXPECT_EQ(m["description"], "data/amos2.json");
  EXPECT_EQ(m["seeds"]["rule"], "FNV-1a(\"SEED/EXPERIMENT/KEY\")");  // not paths: unchanged
  EXPECT_EQ(m["shard"], "0/2");
  EXPECT_EQ(m.dump().find(tmp.string()), std::string::npos) << m.dump();
  // Read back: relative to the directory, data/REL in the data directory, absolute (older files) as is.
  EXPECT_TRUE(fs::equivalent(amos::resolveRecordedPath("../weights/weights.json", dir), table));
  EXPECT_TRUE(fs::equivalent(amos::resolveRecordedPath("data/amos2.json", dir), amos::dataDir() + "/amos2.json"));
  EXPECT_EQ(amos::resolveRecordedPath(table, dir), table);
  fs::remove_all(tmp);
}
