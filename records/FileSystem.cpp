#include "records/FileSystem.h"

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace amos::records {

void makeDirectories(const std::string& dir) {
  std::string path;
  std::stringstream ss(dir);
  std::string part;
  if (!dir.empty() && dir[0] == '/') path = "/";
  while (std::getline(ss, part, '/')) {
    if (part.empty()) continue;
    path += part + "/";
    if (::mkdir(path.c_str(), 0755) != 0 && errno != EEXIST)
      throw std::runtime_error(dir + ": cannot create directory: " + std::strerror(errno));
  }
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
    throw std::runtime_error(dir + ": not a directory");
}

void checkCanCreate(const std::string& file) {
  const auto slash = file.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : file.substr(0, slash);
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0)
    throw std::runtime_error(file + ": cannot create: " + dir + ": " + std::strerror(errno));
  if (!S_ISDIR(st.st_mode)) throw std::runtime_error(file + ": cannot create: " + dir + " is not a directory");
  if (::access(dir.c_str(), W_OK) != 0)
    throw std::runtime_error(file + ": cannot create: " + dir + ": " + std::strerror(errno));
  if (::stat(file.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) throw std::runtime_error(file + ": is a directory");
}

std::vector<std::string> directoryEntries(const std::string& dir) {
  std::vector<std::string> names;
  DIR* d = ::opendir(dir.c_str());
  if (!d) {
    if (errno == ENOENT) return names;
    throw std::runtime_error(dir + (errno == ENOTDIR ? ": not a directory" : ": cannot read: " + std::string(std::strerror(errno))));
  }
  while (const dirent* e = ::readdir(d)) {
    const std::string n = e->d_name;
    if (n != "." && n != "..") names.push_back(n);
  }
  ::closedir(d);
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace amos::records
