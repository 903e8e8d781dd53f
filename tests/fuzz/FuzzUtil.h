// Helpers shared by the libFuzzer targets (see docs/reliability.md).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <fstream>
#include <optional>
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

// Runs `load`, which reads outside input. A refusal must be an E whose message starts with
// `name` (the file, so the user knows what was refused; the readers add field or line):
// returns the value, or std::nullopt when it was refused; any other refusal is a crash.
template <class E = std::runtime_error, class Load>
auto loadOrRefused(const std::string& name, Load&& load) -> std::optional<decltype(load())> {
  try {
    return load();
  } catch (const E& e) {
    if (std::string(e.what()).rfind(name, 0) != 0) {
      std::fprintf(stderr, "refusal does not start with '%s': %s\n", name.c_str(), e.what());
      std::abort();
    }
    return std::nullopt;
  }
}

}  // namespace amos::fuzz
