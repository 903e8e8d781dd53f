// Reading a line file (records.jsonl) line by line, so that memory does not grow with the
// file: one 64 KiB chunk and the longest line are held, not the whole text (issue 33,
// class 7). Same limits, FIFO handling and stop checks as readFileLimited (ReadFile.h).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "common/ReadFile.h"

namespace amos {

struct LinesRead {
  long lines = 0;            // complete lines (ending in '\n')
  std::uint64_t bytes = 0;   // of the complete lines: where a partial last line starts
  std::uint64_t partial = 0; // bytes after the last '\n' (0: none)
};

// fn(line, number, complete) for every line of PATH, without its '\n', numbered from 1; a
// last line without a newline (what a crash of the writer leaves) comes last with complete
// false. The line's text is valid only during the call.
template <class F>
LinesRead forEachLine(const std::string& path, std::uint64_t limit, F&& fn) {
  LinesRead r;
  std::string carry;  // the start of a line that continues in the next chunk
  readFileChunks(
      path, limit, [](std::uint64_t) {},
      [&](const char* data, std::size_t n) {
        std::size_t pos = 0;
        while (pos < n) {
          const void* hit = std::memchr(data + pos, '\n', n - pos);
          if (!hit) {
            carry.append(data + pos, n - pos);
            break;
          }
          const std::size_t end = static_cast<std::size_t>(static_cast<const char*>(hit) - data);
          std::string_view line(data + pos, end - pos);
          if (!carry.empty()) {
            carry.append(line.data(), line.size());
            line = carry;
          }
          ++r.lines;
          r.bytes += line.size() + 1;
          fn(line, r.lines, true);
          carry.clear();  // keeps its capacity: bounded by the longest line
          pos = end + 1;
        }
      });
  if (!carry.empty()) {
    r.partial = carry.size();
    fn(std::string_view(carry), r.lines + 1, false);
  }
  return r;
}

}  // namespace amos
