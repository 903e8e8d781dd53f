#include "records/RelativePaths.h"

#include "common/Provenance.h"

namespace amos::records {

std::string relativizePathsIn(const std::string& text, const std::string& dir) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    // An absolute path starts a word: at the start, or after a space, '(' or '='.
    const bool start = text[i] == '/' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '(' || text[i - 1] == '=');
    if (!start) {
      out += text[i++];
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && text[j] != ' ' && text[j] != ')' && text[j] != ',' && text[j] != ';') ++j;
    out += amos::pathRelativeTo(text.substr(i, j - i), dir);
    i = j;
  }
  return out;
}

void relativizePaths(nlohmann::json& j, const std::string& dir) {
  if (j.is_string()) {
    const std::string& s = j.get_ref<const std::string&>();
    if (s.find('/') != std::string::npos) j = relativizePathsIn(s, dir);
  } else if (j.is_structured()) {
    for (auto& v : j) relativizePaths(v, dir);
  }
}

}  // namespace amos::records
