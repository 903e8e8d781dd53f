// No absolute path in a bundle (it is moved, shared, published): every text file the
// bundle writes goes through PathNames (reports/Bundle).
#pragma once

#include <bitset>
#include <string>
#include <unordered_map>
#include <vector>

namespace amos::reports {

// Writes the inputs relative to the results given and any other absolute path by its file name.
class PathNames {
 public:
  PathNames() = default;
  explicit PathNames(const std::vector<std::string>& inputs);
  std::string text(const std::string& in) const;

 private:
  void add(const std::string& from, const std::string& to);
  static bool pathChar(char c);
  static bool isStart(char c);
  static bool isEnd(char c);
  static std::string fileNamesOnly(const std::string& s);
  // Linear in the text and the inputs (issue 33, class 9: with 32 000 inputs every file of the
  // bundle was scanned once per input): one pass over the text, a hash lookup per length.
  std::unordered_map<std::string, std::string> subs_;  // from -> to (the first given wins)
  std::vector<std::size_t> lengths_;                   // distinct lengths of the froms, longest first
  std::bitset<256> firsts_;                            // first characters of the froms
};

}  // namespace amos::reports
