// records::fnv1aHex / fileHash (the one hasher) and the tolerant field readers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "records/Hash.h"
#include "records/JsonFields.h"

using namespace amos::records;
using nlohmann::json;

TEST(Hash, Fnv1a64KnownValues) {
  EXPECT_EQ(fnv1aHex(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1aHex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(fnv1aHex("foobar"), "85944171f73967e8");
}

TEST(Hash, FileHashIsTheHashOfItsBytes) {
  const std::string p = ::testing::TempDir() + "amos_records_hash";
  std::ofstream(p, std::ios::binary) << std::string("ab\0c\n", 5);
  EXPECT_EQ(fileHash(p), fnv1aHex(std::string("ab\0c\n", 5)));
  std::remove(p.c_str());
  EXPECT_THROW(fileHash(p), std::runtime_error);
}

TEST(JsonFields, NumbersTextFlagsCountsObjects) {
  const json j = {{"x", 1.5}, {"s", "hi"}, {"b", true}, {"f", false}, {"n", nullptr}, {"k", 7.9},
                  {"big", 1e300}, {"o", {{"a", 1}}}};
  EXPECT_DOUBLE_EQ(numberOr(j, "x"), 1.5);
  EXPECT_TRUE(std::isnan(numberOr(j, "s")));
  EXPECT_TRUE(std::isnan(numberOr(j, "n")));
  EXPECT_TRUE(std::isnan(numberOr(j, "absent")));
  EXPECT_DOUBLE_EQ(numberOr(j, "absent", -1), -1);
  EXPECT_TRUE(std::isnan(numberOr(json::array({1}), "x")));
  EXPECT_EQ(textOr(j, "s"), "hi");
  EXPECT_EQ(textOr(j, "x"), "");
  EXPECT_EQ(textOr(j, "absent", "d"), "d");
  EXPECT_TRUE(isTrue(j, "b"));
  EXPECT_FALSE(isTrue(j, "f"));
  EXPECT_FALSE(isTrue(j, "x"));
  EXPECT_FALSE(isTrue(json(3), "b"));
  EXPECT_EQ(countOr0(j, "k"), 7);
  EXPECT_EQ(countOr0(j, "big"), 0);
  EXPECT_EQ(countOr0(j, "s"), 0);
  EXPECT_EQ(objectOrEmpty(j, "o").at("a"), 1);
  EXPECT_TRUE(objectOrEmpty(j, "x").empty());
  EXPECT_TRUE(objectOrEmpty(json("str"), "o").is_object());
}
