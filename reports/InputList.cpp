#include "reports/InputList.h"

#include <filesystem>

#include "plot/InputFile.h"

namespace amos::reports {
namespace fs = std::filesystem;

namespace {

// NAME must be a relative path below the listing directory: one trailing "/" allowed, no
// empty, "." or ".." part (split on "/" itself: fs::path collapses "a//b").
bool belowDir(std::string name) {
  if (!name.empty() && name.back() == '/') name.pop_back();
  if (name.empty() || name.front() == '/') return false;
  std::size_t from = 0;
  while (true) {
    const std::size_t to = name.find('/', from);
    const std::string part = name.substr(from, to - from);
    if (part.empty() || part == "." || part == "..") return false;
    if (to == std::string::npos) return true;
    from = to + 1;
  }
}

std::string joined(const std::string& dir, std::string name) {
  if (name.back() == '/') name.pop_back();
  return dir.back() == '/' ? dir + name : dir + "/" + name;
}

bool isList(const fs::path& dir) {
  const fs::path list = dir / kInputListFile;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(list, ec))) return false;
  if (!fs::is_regular_file(list, ec))
    throw InputError(list.string() + ": not a regular file (a directory, a device or a broken link?); cannot read it");
  return true;
}

}  // namespace

std::vector<std::string> expandInputLists(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const std::string& p : paths) {
    if (p.empty() || !isList(p)) {
      out.push_back(p);
      continue;
    }
    const std::string file = (fs::path(p) / kInputListFile).string();
    const nlohmann::json doc = readJsonFile(file);
    if (!doc.is_object() || !doc.contains("inputs") || !doc["inputs"].is_array() || doc["inputs"].empty())
      throw InputError(file + ": expected an object with a non-empty \"inputs\" array of subdirectory names");
    for (const nlohmann::json& e : doc["inputs"]) {
      const std::string entry = file + ": inputs entry " + e.dump();
      if (!e.is_string() || !belowDir(e.get<std::string>()))
        throw InputError(entry + " is not a subdirectory (a relative path without empty, \".\" or \"..\" parts)");
      const std::string sub = joined(p, e.get<std::string>());
      std::error_code ec;
      if (!fs::exists(sub, ec)) throw InputError(entry + ": " + sub + ": no such file or directory");
      if (!fs::is_directory(sub, ec)) throw InputError(entry + ": " + sub + " is not a directory");
      if (isList(sub)) throw InputError(entry + ": " + sub + " holds a " + kInputListFile + " itself; lists do not nest");
      out.push_back(sub);
    }
  }
  return out;
}

}  // namespace amos::reports
