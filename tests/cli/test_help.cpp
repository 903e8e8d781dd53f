// The --help texts (and so the man pages help2man makes of them): no option description has
// a word cut in two at a line end; `amos --help`'s table fits 80 columns with its summaries
// in one column, two spaces or more after the longest name.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "tests/cli/Subprocess.h"

namespace amos::clitest {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// The subcommands of `amos --help`'s table, each at the summary column `column`.
std::vector<std::string> subcommands(const std::string& help, std::size_t* column) {
  std::vector<std::string> names;
  *column = 0;
  for (const std::string& l : lines(help)) {
    if (l.size() < 4 || l.compare(0, 2, "  ") != 0 || l[2] == ' ') continue;
    const std::size_t end = l.find(' ', 2), start = l.find_first_not_of(' ', end);
    names.push_back(l.substr(2, end - 2));
    if (*column == 0) *column = start;
    EXPECT_EQ(start, *column) << "summary out of its column: '" << l << "'";
    EXPECT_GE(start - end, 2u) << "help2man needs two spaces between name and summary: '" << l << "'";
  }
  return names;
}

TEST(Help, TheCommandTableFitsEightyColumns) {
  const RunResult r = runAmos({"--help"}, 30.0);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::size_t column = 0;
  EXPECT_GE(subcommands(r.out, &column).size(), 10u) << r.out;
  for (const std::string& l : lines(r.out)) EXPECT_LE(l.size(), 80u) << "'" << l << "'";
}

// boost writes a description line of up to 79 columns and breaks it at its last space,
// unless that space is in the line's first half: then it cuts the word at the full width.
// So a full-width line that ends inside a word longer than half the description width is a
// cut (amos 45666bd: "--gait arg  wave|tetrapod|...|slow-tr" / "ipod|fast-tripod").
TEST(Help, NoOptionDescriptionHasAWordCutInTwo) {
  const RunResult top = runAmos({"--help"}, 30.0);
  ASSERT_EQ(top.exit_code, 0) << top.err;
  std::size_t column = 0;
  for (const std::string& sub : subcommands(top.out, &column)) {
    const RunResult r = runAmos({sub, "--help"}, 30.0);
    ASSERT_EQ(r.exit_code, 0) << sub << ": " << r.err;
    const std::vector<std::string> ls = lines(r.out);
    // Every description starts at the column of --help's own ("show this help").
    std::size_t desc = std::string::npos, last = 0;
    for (std::size_t i = 0; i < ls.size(); ++i)
      if (ls[i].find("[ --help ]") != std::string::npos) desc = ls[i].find("show this help"), last = i;
    ASSERT_NE(desc, std::string::npos) << sub << ":\n" << r.out;
    for (std::size_t i = 0; i <= last; ++i) {
      const std::string& l = ls[i];
      if (l.size() < 79 || l.back() == ' ' || l.compare(0, 2, "  ") != 0) continue;
      const std::string tail = l.substr(l.rfind(' ') + 1);
      EXPECT_LT(tail.size(), (79 - desc) / 2) << "amos " << sub << " --help cuts '" << tail << "' at the line end:\n" << l;
    }
  }
}

}  // namespace
}  // namespace amos::clitest
