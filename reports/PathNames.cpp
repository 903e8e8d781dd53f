// Inputs shown as given (or relative to their common directory), other absolute paths by
// their last component, whole path components only.
#include "reports/PathNames.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <functional>

namespace amos::reports {
namespace fs = std::filesystem;

PathNames::PathNames(const std::vector<std::string>& inputs) {
  auto trim = [](std::string p) {
    while (p.size() > 1 && p.back() == '/') p.pop_back();
    return p;
  };
  // Inputs all given relative (and inside the working directory) are shown as given;
  // otherwise every input relative to the closest directory holding all of them.
  bool relative = true;
  for (const std::string& i : inputs)
    if (fs::path(i).is_absolute() || i.rfind("..", 0) == 0) relative = false;
  std::vector<fs::path> abs;
  for (const std::string& i : inputs) abs.push_back(fs::absolute(trim(i)).lexically_normal());
  fs::path base;
  for (const fs::path& a : abs) {
    const fs::path parent = a.parent_path();
    if (base.empty()) {
      base = parent;
      continue;
    }
    fs::path common;
    for (auto x = base.begin(), y = parent.begin(); x != base.end() && y != parent.end() && *x == *y; ++x, ++y) common /= *x;
    base = common;
  }
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const std::string given = trim(inputs[k]);
    std::string shown = relative ? given : abs[k].lexically_relative(base).generic_string();
    if (shown.empty() || shown == ".") shown = abs[k].filename().string();
    add(abs[k].string(), shown);
    std::error_code ec;
    const fs::path canon = fs::weakly_canonical(abs[k], ec);
    if (!ec) add(canon.string(), shown);
    if (given != shown) add(given, shown);
  }
  std::sort(lengths_.begin(), lengths_.end(), std::greater<std::size_t>());
}
std::string PathNames::text(const std::string& s) const {
  // Left to right, the longest input path at each place: whole path components only ("/a/res"
  // is not a prefix of "/a/results"), as the replacements go.
  std::string o;
  o.reserve(s.size());
  for (std::size_t i = 0; i < s.size();) {
    bool hit = false;
    if ((o.empty() || isStart(o.back())) && firsts_[static_cast<unsigned char>(s[i])]) {
      for (const std::size_t L : lengths_) {
        const std::size_t end = i + L;
        if (end > s.size() || (end < s.size() && !isEnd(s[end]))) continue;
        const auto it = subs_.find(s.substr(i, L));
        if (it == subs_.end()) continue;
        o += it->second;
        i = end;
        hit = true;
        break;
      }
    }
    if (!hit) o += s[i++];
  }
  return fileNamesOnly(o);
}
void PathNames::add(const std::string& from, const std::string& to) {
  if (from.empty() || from == "/" || !subs_.emplace(from, to).second) return;
  if (std::find(lengths_.begin(), lengths_.end(), from.size()) == lengths_.end()) lengths_.push_back(from.size());
  firsts_.set(static_cast<unsigned char>(from[0]));
}
bool PathNames::pathChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '~' || c == '+'; }
bool PathNames::isStart(char c) { return !pathChar(c) && c != '/'; }
bool PathNames::isEnd(char c) { return !pathChar(c); }
// Any other absolute path ("/x/y...", at least two components, after a space, quote,
// bracket, '=', ',', ':', ';' (an HTML entity) or at the start) becomes its last component.
std::string PathNames::fileNamesOnly(const std::string& s) {
  std::string o;
  for (std::size_t i = 0; i < s.size();) {
    const bool boundary = i == 0 || std::string(" \t\n\"'(`=,:;[>").find(s[i - 1]) != std::string::npos;
    if (s[i] == '/' && boundary && i + 1 < s.size() && pathChar(s[i + 1])) {
      std::size_t j = i, slashes = 0, last = i;
      while (j < s.size() && (pathChar(s[j]) || s[j] == '/')) {
        if (s[j] == '/') ++slashes, last = j;
        ++j;
      }
      if (slashes >= 2 && last + 1 < j) {
        o += s.substr(last + 1, j - last - 1);
        i = j;
        continue;
      }
    }
    o += s[i++];
  }
  return o;
}

}  // namespace amos::reports
