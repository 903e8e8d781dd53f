// No absolute path in a bundle (it is moved, shared, published): every text file the
// bundle writes goes through PathNames (reports/Bundle).
#pragma once

#include <string>
#include <utility>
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
  std::vector<std::pair<std::string, std::string>> subs_;
};

}  // namespace amos::reports
