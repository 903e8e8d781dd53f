#include "records/Hash.h"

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

std::string fileHash(const std::string& path) { return fnv1aHex(readFileLimited(path, kJsonFileLimit)); }

}  // namespace amos::records
