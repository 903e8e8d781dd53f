#include "common/DataDir.h"

#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

#ifndef AMOS_SOURCE_DATA_DIR
#define AMOS_SOURCE_DATA_DIR "data"
#endif
#ifndef AMOS_INSTALL_DATA_SUBDIR
#define AMOS_INSTALL_DATA_SUBDIR "share/amos"
#endif

namespace amos {

std::string installedDataDir() {
  char buf[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  std::string exe(buf, static_cast<size_t>(n));
  const auto slash = exe.rfind('/');
  if (slash == std::string::npos) return "";
  const std::string dir = exe.substr(0, slash) + "/../" AMOS_INSTALL_DATA_SUBDIR;
  char real[PATH_MAX];
  return realpath(dir.c_str(), real) ? std::string(real) : dir;  // /usr/share/amos, not /usr/bin/../share/amos
}

std::string dataDir() {
  if (const char* env = std::getenv("AMOS_DATA_DIR"); env && *env) return env;
  // Looked up once: the executable does not move while it runs.
  static const std::string found = [] {
    const std::string installed = installedDataDir();
    if (!installed.empty() && std::ifstream(installed + "/amos2.json").good()) return installed;
    return std::string(AMOS_SOURCE_DATA_DIR);
  }();
  return found;
}

std::string recordedDataPath(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) return path;
  // Inside the data directory as written (a file there may be a symlink to elsewhere), or
  // once both are resolved (the directory itself reached through a symlink).
  const auto inside = [](const fs::path& file, const fs::path& dir) -> std::string {
    const fs::path rel = file.lexically_relative(dir);
    if (rel.empty() || *rel.begin() == "..") return "";
    return rel == "." ? "data" : (fs::path("data") / rel).generic_string();
  };
  std::error_code e1, e2;
  const fs::path file = fs::absolute(path, e1).lexically_normal(), dir = fs::absolute(dataDir(), e2).lexically_normal();
  if (!e1 && !e2)
    if (std::string r = inside(file, dir); !r.empty()) return r;
  const fs::path realFile = fs::weakly_canonical(path, e1), realDir = fs::weakly_canonical(dataDir(), e2);
  if (e1 || e2) return path;
  const std::string r = inside(realFile, realDir);
  return r.empty() ? path : r;
}

}  // namespace amos
