// records/SameRun.h: one run computed twice is the same run; any other difference is not.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "records/SameRun.h"

using nlohmann::json;
using amos::records::sameRun;

namespace {

json run() {
  return {{"key", "h=0.110/c=0.03/rep=1"}, {"outcome", "converged"}, {"rho1", 0.2645571345526143},
          {"params", {{"seed", 425720981}, {"h_m", 0.11}}}, {"wall_s", 391.78}, {"cpu_s", 240.22}};
}

TEST(SameRun, OtherTimingsAreTheSameRun) {
  json b = run();
  b["wall_s"] = 1200.5;
  b["cpu_s"] = 310.0;
  EXPECT_TRUE(sameRun(run(), b));
  b.erase("cpu_s");  // a writer that did not measure it
  EXPECT_TRUE(sameRun(run(), b));
}

TEST(SameRun, AnyOtherDifferenceIsNot) {
  json b = run();
  b["rho1"] = 0.2645571345526144;
  EXPECT_FALSE(sameRun(run(), b));
  b = run();
  b["params"]["seed"] = 1;
  EXPECT_FALSE(sameRun(run(), b));
  b = run();
  b["wall"] = 1.0;  // an extra field
  EXPECT_FALSE(sameRun(run(), b));
  b = run();
  b["params"]["wall_s"] = 2.0;  // only the record's own timings are set aside
  EXPECT_FALSE(sameRun(run(), b));
  EXPECT_FALSE(sameRun(run(), json::array()));
}

}  // namespace
