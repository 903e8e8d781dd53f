// Numbers in text a person reads: "600 s", "0.25 s", "1e-06", never std::to_string's
// fixed six decimals ("600.000000 s").
#pragma once

#include <cstdio>
#include <string>

namespace amos {

// At most six significant digits, no trailing zeros (printf's %g).
inline std::string shortNumber(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

}  // namespace amos
