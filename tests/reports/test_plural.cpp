// common/Plural.h: the one helper for counts in human-readable text.
#include <gtest/gtest.h>

#include <cstddef>

#include "common/Plural.h"

TEST(Plural, OneIsSingularEverythingElsePlural) {
  EXPECT_EQ(amos::plural(1, "record"), "1 record");
  EXPECT_EQ(amos::plural(0, "record"), "0 records");
  EXPECT_EQ(amos::plural(2, "run"), "2 runs");
  EXPECT_EQ(amos::plural(std::size_t{1}, "job"), "1 job");
  EXPECT_EQ(amos::plural(450L, "run"), "450 runs");
  EXPECT_EQ(amos::plural(-1, "trial"), "-1 trials");
  EXPECT_EQ(amos::plural(1, "directory", "directories"), "1 directory");
  EXPECT_EQ(amos::plural(3, "directory", "directories"), "3 directories");
  EXPECT_EQ(amos::plural(2, "kept series", "kept series"), "2 kept series");
}
