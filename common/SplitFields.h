// The one comma split of amos's CSV readers and list options: every field counts, an empty
// last one too (std::getline would drop it from "0.02,0.04,"), so a reader can reject it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace amos {

inline std::vector<std::string> splitFields(const std::string& line, char sep = ',') {
  std::vector<std::string> f;
  for (std::size_t start = 0;;) {
    const std::size_t at = line.find(sep, start);
    f.push_back(line.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return f;
    start = at + 1;
  }
}

}  // namespace amos
