#include "records/Hash.h"

#include <sys/stat.h>

#include <cstdint>
#include <iomanip>
#include <sstream>

#include "common/ReadFile.h"

namespace amos::records {

std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string fnv1aHex(const std::string& bytes) {
  const std::uint64_t h = fnv1a64(bytes);
  std::ostringstream os;
  os << std::hex << std::setw(16) << std::setfill('0') << h;
  return os.str();
}

std::string fileHash(const std::string& path) {
  // The fingerprint is a second read of a file the command has read already: a FIFO would
  // wait for a second writer, or give another content (issue 33, class 8).
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISFIFO(st.st_mode))
    throw std::runtime_error(path + ": is a FIFO; this command reads it twice (its content, then its fingerprint for the "
                             "record of the data it used): give a regular file");
  return fnv1aHex(readFileLimited(path, kJsonFileLimit));
}

}  // namespace amos::records
