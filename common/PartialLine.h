// One rule for line-based files (docs/reliability.md): a last line without its newline is
// what a crash of the writer leaves; readers skip it and report its size.
#pragma once

#include <string>

namespace amos {

// Cuts a last line that has no newline off text (when text has at least one complete
// line) and returns its size in bytes (0: nothing cut).
inline long dropPartialLastLine(std::string& text) {
  const std::size_t last_nl = text.rfind('\n');
  if (last_nl == std::string::npos || last_nl + 1 >= text.size()) return 0;
  const long partial = static_cast<long>(text.size() - last_nl - 1);
  text.resize(last_nl + 1);
  return partial;
}

}  // namespace amos
