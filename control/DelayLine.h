// A delay line (ring buffer) counted in control steps.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace amos::control {

struct DelayLine {
  std::vector<double> buffer;
  int pos = 0;  // write position

  explicit DelayLine(int size = 1) : buffer(static_cast<std::size_t>(size), 0.0) {}
  void write(double v) { buffer[pos] = v; }
  // Value written `delay` steps ago (delay 0 = the value written this step).
  double read(int delay) const {
    const int n = static_cast<int>(buffer.size());
    const int r = (pos - delay) % n;
    return buffer[r < 0 ? r + n : r];
  }
  void advance() { pos = (pos + 1) % static_cast<int>(buffer.size()); }
  // Zeroes what it holds; the write position stays (the original's Delayline::Reset()).
  void clear() { std::fill(buffer.begin(), buffer.end(), 0.0); }
};

}  // namespace amos::control
