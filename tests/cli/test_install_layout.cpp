// Where amos finds its data files (common/DataDir.h): an amos laid out as `cmake --install`
// and the .deb lay it out (PREFIX/bin/amos, PREFIX/share/amos) reads PREFIX/share/amos, not
// the source tree; AMOS_DATA_DIR overrides that; every module (description, servo
// constants) follows the same rule.
#include <gtest/gtest.h>
#include <limits.h>
#include <stdlib.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "Subprocess.h"

using namespace amos::clitest;

namespace {

std::string realPath(const std::string& p) {
  char buf[PATH_MAX];
  return realpath(p.c_str(), buf) ? std::string(buf) : p;
}

int sh(const std::string& cmd) { return std::system(cmd.c_str()); }

// PREFIX/bin/amos (a copy of the built one) and PREFIX/share/amos (a copy of data/).
struct InstalledCopy {
  TempDir dir;
  std::string prefix, exe, data;
  InstalledCopy() {
    prefix = realPath(dir.path());
    exe = prefix + "/bin/amos";
    data = prefix + "/share/amos";
    EXPECT_EQ(sh("mkdir -p '" + prefix + "/bin' '" + data + "' && cp '" AMOS_EXE "' '" + exe + "' && cp -r '" +
                 std::string(AMOS_DATA_DIR) + "/.' '" + data + "'"),
              0);
  }
  // Runs a one-step trial with the environment prefix env ("" or "AMOS_DATA_DIR=..."),
  // returns its exit code; stderr in PREFIX/err.
  int trial(const std::string& exe_path, const std::string& env) const {
    return sh("env -u AMOS_DATA_DIR " + env + " '" + exe_path + "' trial --time-limit 0.1 --json --out '" + prefix +
              "/out' >'" + prefix + "/stdout.json' 2>'" + prefix + "/err'");
  }
  // From --json on stdout, which names files as found: summary.json writes a data file as
  // "data/amos2.json" wherever it came from (issue #34).
  std::string descriptionUsed() const {
    return nlohmann::json::parse(readFile(prefix + "/stdout.json")).at("description").get<std::string>();
  }
};

}  // namespace

TEST(InstallLayout, InstalledAmosReadsShareAmosNextToItsBin) {
  InstalledCopy c;
  ASSERT_EQ(c.trial(c.exe, ""), 0) << readFile(c.prefix + "/err");
  EXPECT_EQ(c.descriptionUsed(), c.data + "/amos2.json");
}

TEST(InstallLayout, BuiltAmosReadsTheSourceTreesData) {
  InstalledCopy c;
  ASSERT_EQ(c.trial(AMOS_EXE, ""), 0) << readFile(c.prefix + "/err");
  EXPECT_EQ(c.descriptionUsed(), std::string(AMOS_DATA_DIR) + "/amos2.json");
}

TEST(InstallLayout, AmosDataDirOverridesTheInstalledData) {
  InstalledCopy c;
  ASSERT_EQ(sh("mkdir -p '" + c.prefix + "/other' && cp -r '" + c.data + "/.' '" + c.prefix + "/other'"), 0);
  ASSERT_EQ(c.trial(c.exe, "AMOS_DATA_DIR='" + c.prefix + "/other'"), 0) << readFile(c.prefix + "/err");
  EXPECT_EQ(c.descriptionUsed(), c.prefix + "/other/amos2.json");
}

TEST(InstallLayout, TheServoConstantsComeFromTheSameDirectory) {
  InstalledCopy c;
  writeFile(c.data + "/servo_electrical.json", "{ not json");
  EXPECT_EQ(c.trial(c.exe, ""), 1 << 8);  // exit code 1, as std::system reports it
  const std::string err = readFile(c.prefix + "/err");
  EXPECT_NE(err.find(c.data + "/servo_electrical.json"), std::string::npos) << err;
}
