#include "app/AtomicFile.h"

#include <cstdio>
#include <stdexcept>
#include <unistd.h>

namespace amos::app {

void writeFileAtomic(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write (" + tmp + ")");
    out << content;
    out.flush();
    if (!out) throw std::runtime_error(path + ": write failed");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot rename temporary file into place");
  }
}

PartFile::PartFile(const std::string& path) : path_(path), out_(path + ".part", std::ios::trunc) {
  if (!out_) throw std::runtime_error(path + ".part: cannot write");
}

void PartFile::commit() {
  out_.flush();
  if (!out_) throw std::runtime_error(path_ + ".part: write failed");
  out_.close();
  if (std::rename((path_ + ".part").c_str(), path_.c_str()) != 0)
    throw std::runtime_error(path_ + ": cannot rename .part file into place");
}

}  // namespace amos::app
