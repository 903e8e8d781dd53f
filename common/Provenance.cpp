#include "common/Provenance.h"

#include <filesystem>
#include <system_error>

#include "common/DataDir.h"

#ifndef AMOS_SOURCE_DATA_DIR
#define AMOS_SOURCE_DATA_DIR "data"
#endif

namespace amos {
namespace fs = std::filesystem;

namespace {
fs::path resolved(const std::string& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : r;
}
}  // namespace

std::string repositoryResultsDir() {
  return (resolved(AMOS_SOURCE_DATA_DIR).parent_path() / "results").string();
}

bool isUnder(const std::string& path, const std::string& dir) {
  const fs::path rel = resolved(path).lexically_relative(resolved(dir));
  return !rel.empty() && *rel.begin() != "..";
}

bool isDirtyCommit(const std::string& commit) {
  const std::string tail = "-dirty";
  return commit.size() >= tail.size() && commit.compare(commit.size() - tail.size(), tail.size(), tail) == 0;
}

std::string dirtyRefusal(const std::string& command, const std::string& commit, const std::string& out,
                         const std::string& results_dir) {
  if (!isDirtyCommit(commit) || !isUnder(out, results_dir)) return "";
  return command + ": refusing to write into " + out + ", under the repository's results/, from a build with uncommitted "
         "changes (commit " + commit + "): what is committed there must come from a commit; commit and rebuild, write "
         "elsewhere, or give --allow-dirty (the manifest then says so)";
}

std::string pathRelativeTo(const std::string& path, const std::string& dir) {
  if (path.empty()) return path;
  if (isUnder(path, dataDir())) return recordedDataPath(path);
  const fs::path rel = resolved(path).lexically_relative(resolved(dir));
  return rel.empty() ? path : rel.generic_string();
}

std::string resolveRecordedPath(const std::string& recorded, const std::string& dir) {
  if (recorded.empty() || recorded[0] == '/') return recorded;
  std::error_code ec;
  const fs::path here = fs::path(dir) / recorded;
  if (fs::exists(here, ec)) return here.lexically_normal().string();
  if (recorded.rfind("data/", 0) == 0) return (fs::path(dataDir()) / recorded.substr(5)).string();
  return here.lexically_normal().string();
}

}  // namespace amos
