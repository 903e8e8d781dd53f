// Helpers shared by the libFuzzer targets (see docs/reliability.md).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

namespace amos::fuzz {

// For loaders that take a path: one scratch file per fuzzing process, rewritten for every
// input (on /dev/shm when there is one, so it costs no disk writes).
inline const std::string& scratchPath(const char* ext) {
  static const std::string path = [ext] {
    const char* dir = std::getenv("AMOS_FUZZ_TMP");
    std::string d = dir ? dir : (::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp");
    return d + "/amos-fuzz-" + std::to_string(::getpid()) + ext;
  }();
  static const struct Remove {  // no scratch files left behind
    ~Remove() { std::remove(path.c_str()); }
  } remove;
  return path;
}

inline const std::string& writeScratch(const std::uint8_t* data, std::size_t size, const char* ext) {
  const std::string& p = scratchPath(ext);
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p;
}

// An invariant of the code under test was broken: report it as a crash with a message.
#define AMOS_FUZZ_CHECK(cond)                                                         \
  do {                                                                                \
    if (!(cond)) {                                                                    \
      std::fprintf(stderr, "%s:%d: invariant failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                   \
    }                                                                                 \
  } while (0)

}  // namespace amos::fuzz
