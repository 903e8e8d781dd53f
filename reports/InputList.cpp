#include "reports/InputList.h"

#include <filesystem>

#include "plot/InputFile.h"

namespace amos::reports {
namespace fs = std::filesystem;

namespace {

// NAME must name a subdirectory: relative, no "." or "..", no empty part.
bool plainRelative(const std::string& name) {
  if (name.empty() || fs::path(name).is_absolute()) return false;
  for (const fs::path& part : fs::path(name))
    if (part == ".." || part == "." || part.empty()) return false;
  return true;
}

}  // namespace

std::vector<std::string> expandInputLists(const std::vector<std::string>& paths) {
  std::vector<std::string> out;
  for (const std::string& p : paths) {
    const fs::path list = fs::path(p) / kInputListFile;
    std::error_code ec;
    if (!fs::is_regular_file(list, ec)) {
      out.push_back(p);
      continue;
    }
    const std::string file = list.string();
    const nlohmann::json doc = readJsonFile(file);
    if (!doc.is_object() || !doc.contains("inputs") || !doc["inputs"].is_array() || doc["inputs"].empty())
      throw InputError(file + ": expected an object with a non-empty \"inputs\" array of subdirectory names");
    std::string dir = p;
    while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
    for (const nlohmann::json& e : doc["inputs"]) {
      if (!e.is_string() || !plainRelative(e.get<std::string>()))
        throw InputError(file + ": inputs entry " + e.dump() + " is not a subdirectory name (relative, without \".\" or \"..\")");
      const std::string sub = dir + "/" + e.get<std::string>();
      if (!fs::is_directory(sub, ec))
        throw InputError(file + ": inputs entry " + e.dump() + ": " + sub + " is not a directory");
      out.push_back(sub);
    }
  }
  return out;
}

}  // namespace amos::reports
