// SplitMix64's finaliser: a well-mixed 64-bit value from any 64-bit input (seeds derived from
// seeds or hashes, so that nearby inputs give unrelated outputs).
#pragma once

#include <cstdint>

namespace amos {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace amos
